<!-- Maze2D (SCENARIOS.md): a 50 x 50 m maze on a 1 m lattice. Lattice points (spawn + whole steps)
     are cell centres (k + 0.5); walls (0.2 m thick, 1 m high) lie on cell boundaries, so the 0.25 m
     robot box has 0.15 m clearance in every free cell and a move across a wall is blocked. Three long
     dividers make a serpentine: the shortest danger-free path from either spawn to the goal is well
     over 100 moves (checked by the tests); landmarks (position readings) sit in alcoves off the route
     and danger zones (terminal, -800) narrow it. -->
<mujoco model="maze2d">
  <option timestep="0.002"/>
  <visual>
    <global offwidth="1920" offheight="1440"/>
    <quality shadowsize="4096" offsamples="8"/>
    <headlight ambient="0.35 0.35 0.38" diffuse="0.45 0.45 0.45" specular="0.05 0.05 0.05"/>
    <map znear="0.01" zfar="400"/>
  </visual>
  <asset>
    <texture name="sky" type="skybox" builtin="flat" rgb1="0.69 0.69 0.8" rgb2="0.69 0.69 0.8" width="32" height="32"/>
    <texture name="grid" type="2d" builtin="checker" rgb1="0.93 0.93 0.93" rgb2="0.9 0.9 0.9" mark="edge" markrgb="0.8 0.8 0.82" width="256" height="256"/>
    <material name="floor" texture="grid" texuniform="true" texrepeat="0.5 0.5" reflectance="0"/>
    <material name="obstacle" rgba="0.86 0.86 0.88 1" specular="0.1"/>
  </asset>
  <custom>
    <text name="scenario" data="navigation"/>
    <numeric name="bounds" data="0 0 0 50 50 1"/>
    <numeric name="step_size" data="1"/>
    <numeric name="slip_prob" data="0.2"/>
    <numeric name="obs_noise" data="0.1"/>
    <numeric name="step_reward" data="-0.1"/>
    <numeric name="goal_reward" data="800"/>
    <numeric name="danger_reward" data="-800"/>
    <numeric name="max_steps" data="800"/>
    <numeric name="discount" data="0.99"/>
    <!-- the reference planner (RRT-Connect) in this maze: 4 m edges that extend up to a wall,
         10000 iterations (sim/episode.cc explains the choice) -->
    <numeric name="rrt_range" data="4"/>
    <numeric name="rrt_extend" data="1"/>
    <numeric name="rrt_max_iterations" data="10000"/>
  </custom>
  <include file="../models/robot2d.xml"/>
  <worldbody>
    <light name="sun" directional="true" pos="25 25 40" dir="-0.3 -0.2 -1" diffuse="0.55 0.55 0.55" castshadow="true"/>
    <light name="fill" directional="true" pos="25 25 40" dir="0.3 0.4 -1" diffuse="0.2 0.2 0.2" castshadow="false"/>
    <geom name="floor" type="plane" pos="25 25 0" size="25 25 0.1" material="floor"/>
    <geom name="wall0" type="box" pos="25 0 0.5" size="25.1 0.1 0.5" material="obstacle"/>
    <geom name="wall1" type="box" pos="25 50 0.5" size="25.1 0.1 0.5" material="obstacle"/>
    <geom name="wall2" type="box" pos="0 25 0.5" size="0.1 25.1 0.5" material="obstacle"/>
    <geom name="wall3" type="box" pos="50 25 0.5" size="0.1 25.1 0.5" material="obstacle"/>
    <geom name="wall4" type="box" pos="12 20 0.5" size="0.1 20.1 0.5" material="obstacle"/>
    <geom name="wall5" type="box" pos="25 30 0.5" size="0.1 20.1 0.5" material="obstacle"/>
    <geom name="wall6" type="box" pos="38 20 0.5" size="0.1 20.1 0.5" material="obstacle"/>
    <geom name="wall7" type="box" pos="8 20 0.5" size="4.1 0.1 0.5" material="obstacle"/>
    <geom name="wall8" type="box" pos="4 34 0.5" size="4.1 0.1 0.5" material="obstacle"/>
    <geom name="wall9" type="box" pos="6.5 27 0.5" size="2.6 0.1 0.5" material="obstacle"/>
    <geom name="wall10" type="box" pos="15.5 30 0.5" size="3.6 0.1 0.5" material="obstacle"/>
    <geom name="wall11" type="box" pos="21 14 0.5" size="4.1 0.1 0.5" material="obstacle"/>
    <geom name="wall12" type="box" pos="14 22 0.5" size="2.1 0.1 0.5" material="obstacle"/>
    <geom name="wall13" type="box" pos="22.5 40 0.5" size="2.6 0.1 0.5" material="obstacle"/>
    <geom name="wall14" type="box" pos="27.5 22 0.5" size="2.6 0.1 0.5" material="obstacle"/>
    <geom name="wall15" type="box" pos="35.5 30 0.5" size="2.6 0.1 0.5" material="obstacle"/>
    <geom name="wall16" type="box" pos="30.5 36 0.5" size="2.6 0.1 0.5" material="obstacle"/>
    <geom name="wall17" type="box" pos="34 10 0.5" size="4.1 0.1 0.5" material="obstacle"/>
    <geom name="wall18" type="box" pos="42 4.5 0.5" size="0.1 4.6 0.5" material="obstacle"/>
    <geom name="wall19" type="box" pos="44.5 9 0.5" size="2.6 0.1 0.5" material="obstacle"/>
    <geom name="wall20" type="box" pos="41.5 30 0.5" size="3.6 0.1 0.5" material="obstacle"/>
    <geom name="wall21" type="box" pos="47 18 0.5" size="3.1 0.1 0.5" material="obstacle"/>
    <geom name="wall22" type="box" pos="39.5 24 0.5" size="1.6 0.1 0.5" material="obstacle"/>
    <site name="landmark0" type="box" pos="6 46 0.5" size="1 1 0.5" rgba="0.85 0.2 0.85 0.55"/>
    <site name="landmark1" type="box" pos="1 14 0.5" size="1 1 0.5" rgba="0.85 0.2 0.85 0.55"/>
    <site name="landmark2" type="box" pos="18 2 0.5" size="1 1 0.5" rgba="0.85 0.2 0.85 0.55"/>
    <site name="landmark3" type="box" pos="23 33 0.5" size="1 1 0.5" rgba="0.85 0.2 0.85 0.55"/>
    <site name="landmark4" type="box" pos="31 48 0.5" size="1 1 0.5" rgba="0.85 0.2 0.85 0.55"/>
    <site name="landmark5" type="box" pos="36 16 0.5" size="1 1 0.5" rgba="0.85 0.2 0.85 0.55"/>
    <site name="landmark6" type="box" pos="44 46 0.5" size="1 1 0.5" rgba="0.85 0.2 0.85 0.55"/>
    <site name="landmark7" type="box" pos="48 25 0.5" size="1 1 0.5" rgba="0.85 0.2 0.85 0.55"/>
    <site name="landmark8" type="box" pos="40 3 0.5" size="1 1 0.5" rgba="0.85 0.2 0.85 0.55"/>
    <site name="danger0" type="box" pos="14 45 0.5" size="1 1 0.5" rgba="0.9 0.22 0.22 0.55"/>
    <site name="danger1" type="box" pos="18 28.5 0.5" size="4 0.5 0.5" rgba="0.9 0.22 0.22 0.55"/>
    <site name="danger2" type="box" pos="23 5 0.5" size="1 1 0.5" rgba="0.9 0.22 0.22 0.55"/>
    <site name="danger3" type="box" pos="31.5 20.5 0.5" size="4.5 0.5 0.5" rgba="0.9 0.22 0.22 0.55"/>
    <site name="danger4" type="box" pos="44 11 0.5" size="2 1 0.5" rgba="0.9 0.22 0.22 0.55"/>
    <site name="danger5" type="box" pos="46 36 0.5" size="2 0.5 0.5" rgba="0.9 0.22 0.22 0.55"/>
    <site name="danger6" type="box" pos="3.5 38 0.5" size="0.5 2 0.5" rgba="0.9 0.22 0.22 0.55"/>
    <site name="spawn0" type="sphere" pos="2.5 30.5 0.5" size="0.35" rgba="1 0.6 0.2 0.6"/>
    <site name="spawn1" type="sphere" pos="9.5 12.5 0.5" size="0.35" rgba="1 0.6 0.2 0.6"/>
    <site name="goal0" type="sphere" pos="45.5 4.5 0.5" size="0.5" rgba="0.15 0.85 0.2 0.75"/>
  </worldbody>
  <keyframe>
    <key name="home" qpos="2.5 30.5" ctrl="2.5 30.5"/>
  </keyframe>
</mujoco>
