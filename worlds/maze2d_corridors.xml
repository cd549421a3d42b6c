<!-- Maze2D corridors (SCENARIOS.md), written by `tools/worlds/maze2d.py --layout corridors`: edit the
     script, not this file. The project's earlier maze, kept beside the paper's (maze2d.xml) for its
     regression gate. A 50 x 50 m maze of corridors three cells wide on a 1 m lattice: lattice points
     (spawn + whole steps) are cell centres (k + 0.5), walls are 1 m blocks on whole metres, so the
     0.25 m robot box has 0.25 m clearance in a free cell and a move into a block is blocked. The lower
     half mirrors the upper one, and the initial belief is split over the two spawns, so the agent
     cannot tell north from south until a landmark reads its position. The shortest danger-free route
     from either spawn is 140 moves (the tests check at least 100). Each half has five landmarks:
     two on the route's corners and three in alcoves one or two steps off it; two danger zones
     (terminal, -800) per half close a dead end beyond a turn and one lane of a corridor. -->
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
    <!-- the reference planner (RRT-Connect) in these corridors: 4 m edges that extend up to a wall
         and 30000 iterations; `ropras3 world reference worlds/maze2d_corridors.xml` measures 0.8 % failed
         queries with them and 56 % with the defaults (sim/episode.cc explains the entries) -->
    <numeric name="rrt_range" data="4"/>
    <numeric name="rrt_extend" data="1"/>
    <numeric name="rrt_max_iterations" data="30000"/>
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
    <geom name="block0" type="box" pos="25 0.5 0.5" size="25 0.5 0.5" material="obstacle"/>
    <geom name="block1" type="box" pos="0.5 25.5 0.5" size="0.5 24.5 0.5" material="obstacle"/>
    <geom name="block2" type="box" pos="7.5 1.5 0.5" size="2.5 0.5 0.5" material="obstacle"/>
    <geom name="block3" type="box" pos="31 1.5 0.5" size="19 0.5 0.5" material="obstacle"/>
    <geom name="block4" type="box" pos="49 12 0.5" size="1 10 0.5" material="obstacle"/>
    <geom name="block5" type="box" pos="23 5.5 0.5" size="22 0.5 0.5" material="obstacle"/>
    <geom name="block6" type="box" pos="12.5 7 0.5" size="11.5 1 0.5" material="obstacle"/>
    <geom name="block7" type="box" pos="35.5 7 0.5" size="9.5 1 0.5" material="obstacle"/>
    <geom name="block8" type="box" pos="3 25 0.5" size="2 14 0.5" material="obstacle"/>
    <geom name="block9" type="box" pos="28 12.5 0.5" size="20 1.5 0.5" material="obstacle"/>
    <geom name="block10" type="box" pos="14.5 25 0.5" size="9.5 8 0.5" material="obstacle"/>
    <geom name="block11" type="box" pos="35.5 19.5 0.5" size="9.5 2.5 0.5" material="obstacle"/>
    <geom name="block12" type="box" pos="25 25 0.5" size="1 6 0.5" material="obstacle"/>
    <geom name="block13" type="box" pos="34 27.5 0.5" size="8 5.5 0.5" material="obstacle"/>
    <geom name="block14" type="box" pos="49.5 36 0.5" size="0.5 14 0.5" material="obstacle"/>
    <geom name="block15" type="box" pos="43.5 30.5 0.5" size="1.5 2.5 0.5" material="obstacle"/>
    <geom name="block16" type="box" pos="48.5 39 0.5" size="0.5 11 0.5" material="obstacle"/>
    <geom name="block17" type="box" pos="28 37.5 0.5" size="20 1.5 0.5" material="obstacle"/>
    <geom name="block18" type="box" pos="12.5 43.5 0.5" size="11.5 1.5 0.5" material="obstacle"/>
    <geom name="block19" type="box" pos="35.5 43.5 0.5" size="9.5 1.5 0.5" material="obstacle"/>
    <geom name="block20" type="box" pos="25 44.5 0.5" size="1 0.5 0.5" material="obstacle"/>
    <geom name="block21" type="box" pos="7.5 49 0.5" size="2.5 1 0.5" material="obstacle"/>
    <geom name="block22" type="box" pos="30 49 0.5" size="18 1 0.5" material="obstacle"/>
    <geom name="block23" type="box" pos="3 49.5 0.5" size="2 0.5 0.5" material="obstacle"/>
    <geom name="block24" type="box" pos="11 49.5 0.5" size="1 0.5 0.5" material="obstacle"/>
    <site name="landmark0" type="box" pos="11 48.5 0.5" size="1 0.5 0.5" rgba="0.85 0.2 0.85 0.55"/>
    <site name="landmark1" type="box" pos="11 1.5 0.5" size="1 0.5 0.5" rgba="0.85 0.2 0.85 0.55"/>
    <site name="landmark2" type="box" pos="46.5 46.5 0.5" size="1.5 1.5 0.5" rgba="0.85 0.2 0.85 0.55"/>
    <site name="landmark3" type="box" pos="46.5 3.5 0.5" size="1.5 1.5 0.5" rgba="0.85 0.2 0.85 0.55"/>
    <site name="landmark4" type="box" pos="25 43 0.5" size="1 1 0.5" rgba="0.85 0.2 0.85 0.55"/>
    <site name="landmark5" type="box" pos="25 7 0.5" size="1 1 0.5" rgba="0.85 0.2 0.85 0.55"/>
    <site name="landmark6" type="box" pos="6.5 40.5 0.5" size="1.5 1.5 0.5" rgba="0.85 0.2 0.85 0.55"/>
    <site name="landmark7" type="box" pos="6.5 9.5 0.5" size="1.5 1.5 0.5" rgba="0.85 0.2 0.85 0.55"/>
    <site name="landmark8" type="box" pos="25 32 0.5" size="1 1 0.5" rgba="0.85 0.2 0.85 0.55"/>
    <site name="landmark9" type="box" pos="25 18 0.5" size="1 1 0.5" rgba="0.85 0.2 0.85 0.55"/>
    <site name="danger0" type="box" pos="2 40.5 0.5" size="1 1.5 0.5" rgba="0.9 0.22 0.22 0.55"/>
    <site name="danger1" type="box" pos="2 9.5 0.5" size="1 1.5 0.5" rgba="0.9 0.22 0.22 0.55"/>
    <site name="danger2" type="box" pos="25 35.5 0.5" size="3 0.5 0.5" rgba="0.9 0.22 0.22 0.55"/>
    <site name="danger3" type="box" pos="25 14.5 0.5" size="3 0.5 0.5" rgba="0.9 0.22 0.22 0.55"/>
    <site name="spawn0" type="sphere" pos="2.5 46.5 0.5" size="0.35" rgba="1 0.6 0.2 0.6"/>
    <site name="spawn1" type="sphere" pos="2.5 3.5 0.5" size="0.35" rgba="1 0.6 0.2 0.6"/>
    <site name="goal0" type="box" pos="45.5 25 0.5" size="0.5 1 0.5" rgba="0.15 0.85 0.2 0.75"/>
  </worldbody>
  <keyframe>
    <key name="home" qpos="2.5 46.5" ctrl="2.5 46.5"/>
  </keyframe>
</mujoco>
