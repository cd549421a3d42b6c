<!-- Maze2D (SCENARIOS.md) after the paper's Figure 1(b), written by tools/worlds/maze2d.py: edit the
     script, not this file (its docstring says how the figure was read and what we changed).
     A 50 x 50 m room divided by walls into halls and passages, on a 1 m lattice: lattice points
     (spawn + whole steps) are cell centres (k + 0.5), walls are 1 m blocks on whole metres, so the
     0.25 m robot box has 0.25 m clearance and a move into a block is blocked. Two spawns on the west
     side (the initial belief is split over them), eight landmarks, two long danger strips north-west
     of the centre, one along the south wall and a small one at the east wall, the goal in the
     enclosed room on the east. Shortest danger-free route: 123, 105 moves from spawn0, spawn1. -->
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
  </custom>
  <include file="../models/robot2d.xml"/>
  <worldbody>
    <light name="sun" directional="true" pos="25 25 40" dir="-0.3 -0.2 -1" diffuse="0.55 0.55 0.55" castshadow="true"/>
    <light name="fill" directional="true" pos="25 25 40" dir="0.3 0.4 -1" diffuse="0.2 0.2 0.2" castshadow="false"/>
    <geom name="floor" type="plane" pos="25 25 0" size="25 25 0.1" material="floor"/>
    <geom name="wall0" type="box" pos="25 -0.5 0.5" size="26 0.5 0.5" material="obstacle"/>
    <geom name="wall1" type="box" pos="25 50.5 0.5" size="26 0.5 0.5" material="obstacle"/>
    <geom name="wall2" type="box" pos="-0.5 25 0.5" size="0.5 25 0.5" material="obstacle"/>
    <geom name="wall3" type="box" pos="50.5 25 0.5" size="0.5 25 0.5" material="obstacle"/>
    <geom name="block0" type="box" pos="37.5 20.5 0.5" size="0.5 20.5 0.5" material="obstacle"/>
    <geom name="block1" type="box" pos="5.5 4 0.5" size="2.5 1 0.5" material="obstacle"/>
    <geom name="block2" type="box" pos="18.5 4 0.5" size="8.5 1 0.5" material="obstacle"/>
    <geom name="block3" type="box" pos="4 6 0.5" size="1 1 0.5" material="obstacle"/>
    <geom name="block4" type="box" pos="26.5 6.5 0.5" size="0.5 1.5 0.5" material="obstacle"/>
    <geom name="block5" type="box" pos="15 11 0.5" size="12 1 0.5" material="obstacle"/>
    <geom name="block6" type="box" pos="17.5 19 0.5" size="12.5 2 0.5" material="obstacle"/>
    <geom name="block7" type="box" pos="49 20.5 0.5" size="1 1.5 0.5" material="obstacle"/>
    <geom name="block8" type="box" pos="5.5 28.5 0.5" size="1.5 7.5 0.5" material="obstacle"/>
    <geom name="block9" type="box" pos="28.5 31 0.5" size="1.5 10 0.5" material="obstacle"/>
    <geom name="block10" type="box" pos="41.5 21.5 0.5" size="3.5 0.5 0.5" material="obstacle"/>
    <geom name="block11" type="box" pos="39 34 0.5" size="1 7 0.5" material="obstacle"/>
    <geom name="block12" type="box" pos="46 28 0.5" size="4 1 0.5" material="obstacle"/>
    <geom name="block13" type="box" pos="13.5 40.5 0.5" size="13.5 0.5 0.5" material="obstacle"/>
    <geom name="block14" type="box" pos="35 40.5 0.5" size="2 0.5 0.5" material="obstacle"/>
    <geom name="block15" type="box" pos="9.5 43 0.5" size="0.5 2 0.5" material="obstacle"/>
    <geom name="block16" type="box" pos="33.5 42.5 0.5" size="0.5 1.5 0.5" material="obstacle"/>
    <geom name="block17" type="box" pos="5.5 47.5 0.5" size="1.5 2.5 0.5" material="obstacle"/>
    <geom name="block18" type="box" pos="23.5 47.5 0.5" size="1.5 2.5 0.5" material="obstacle"/>
    <geom name="block19" type="box" pos="38.5 47.5 0.5" size="1.5 2.5 0.5" material="obstacle"/>
    <site name="landmark0" type="box" pos="32.5 36.5 0.5" size="1.5 1.5 0.5" rgba="0.85 0.2 0.85 0.55"/>
    <site name="landmark1" type="box" pos="39.5 23.5 0.5" size="1.5 1.5 0.5" rgba="0.85 0.2 0.85 0.55"/>
    <site name="landmark2" type="box" pos="43 16.5 0.5" size="2 1.5 0.5" rgba="0.85 0.2 0.85 0.55"/>
    <site name="landmark3" type="box" pos="24.5 14.5 0.5" size="1.5 1.5 0.5" rgba="0.85 0.2 0.85 0.55"/>
    <site name="landmark4" type="box" pos="31.5 10.5 0.5" size="1.5 1.5 0.5" rgba="0.85 0.2 0.85 0.55"/>
    <site name="landmark5" type="box" pos="1 8.5 0.5" size="1 1.5 0.5" rgba="0.85 0.2 0.85 0.55"/>
    <site name="landmark6" type="box" pos="3.5 1 0.5" size="1.5 1 0.5" rgba="0.85 0.2 0.85 0.55"/>
    <site name="landmark7" type="box" pos="30.5 1.5 0.5" size="1.5 1.5 0.5" rgba="0.85 0.2 0.85 0.55"/>
    <site name="danger0" type="box" pos="18.5 39 0.5" size="7.5 1 0.5" rgba="0.9 0.22 0.22 0.55"/>
    <site name="danger1" type="box" pos="18.5 35 0.5" size="7.5 1 0.5" rgba="0.9 0.22 0.22 0.55"/>
    <site name="danger2" type="box" pos="18 1 0.5" size="6 1 0.5" rgba="0.9 0.22 0.22 0.55"/>
    <site name="danger3" type="box" pos="49.5 24.5 0.5" size="0.5 2.5 0.5" rgba="0.9 0.22 0.22 0.55"/>
    <site name="spawn0" type="sphere" pos="1.5 37.5 0.5" size="0.55" rgba="1 0.6 0.2 0.6"/>
    <site name="spawn1" type="sphere" pos="1.5 13.5 0.5" size="0.55" rgba="1 0.6 0.2 0.6"/>
    <site name="goal0" type="sphere" pos="43 16.5 0.5" size="1" rgba="0.15 0.85 0.2 1"/>
  </worldbody>
  <keyframe>
    <key name="home" qpos="1.5 37.5" ctrl="1.5 37.5"/>
  </keyframe>
</mujoco>
