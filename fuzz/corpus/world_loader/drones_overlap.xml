<!-- Multi-Drone Tag (SCENARIOS.md): four holonomic drones and a target in a 30 x 30 x 4 m
     arena bounded by glass walls, no inner obstacles (the paper's Figure 1). Drones move 0.5 m
     along one of six directions per step; the drones' centres stay in [0, 30]^2 x [0, 4]: the walls'
     inner faces are 0.5 m outside it, so every lattice point is clear of them, and `bounds` (the
     box a drone's body stays in) is that box grown by 0.5 m. The target is the
     mocap body `target`: the environment moves it by the rules of SCENARIOS.md. -->
<mujoco model="dronetag">
  <compiler meshdir="../models/meshes"/>
  <option timestep="0.002" gravity="0 0 0"/>
  <visual>
    <global offwidth="1920" offheight="1440"/>
    <quality shadowsize="4096" offsamples="8"/>
    <headlight ambient="0.35 0.35 0.38" diffuse="0.45 0.45 0.45" specular="0.05 0.05 0.05"/>
    <map znear="0.01" zfar="400"/>
  </visual>
  <asset>
    <texture name="sky" type="skybox" builtin="flat" rgb1="0.69 0.69 0.8" rgb2="0.69 0.69 0.8" width="32" height="32"/>
    <texture name="grid" type="2d" builtin="checker" rgb1="0.88 0.88 0.92" rgb2="0.85 0.85 0.9" mark="edge" markrgb="0.72 0.72 0.78" width="256" height="256"/>
    <material name="floor" texture="grid" texuniform="true" texrepeat="0.5 0.5" reflectance="0"/>
    <material name="obstacle" rgba="0.86 0.86 0.88 1" specular="0.1"/>
  </asset>
  <asset>
    <material name="glass" rgba="0.9 0.9 0.96 0.25" specular="0.3"/>
  </asset>
  <custom>
    <text name="scenario" data="dronetag"/>
    <numeric name="bounds" data="-0.5 -0.5 0 30.5 30.5 4.5"/>
    <numeric name="step_size" data="0.5"/>
    <numeric name="slip_prob" data="0"/>
    <numeric name="obs_noise" data="0.5"/>
    <numeric name="step_reward" data="-0.1"/>
    <numeric name="goal_reward" data="500"/>
    <numeric name="danger_reward" data="0"/>
    <!-- the run ends after 40 planning calls (the paper's "40 planning steps"); max_steps is
         a backstop on primitive moves -->
    <numeric name="max_plans" data="40"/>
    <!-- a run is 40 macro actions: with the target in range every step brings a reading, so
         replanning on readings would spend the 40 calls one step at a time -->
    <numeric name="replan_on_reading" data="0"/>
    <numeric name="max_steps" data="400"/>
    <numeric name="discount" data="0.99"/>
    <numeric name="sense_radius" data="5"/>
    <numeric name="capture_radius" data="1.5"/>
    <numeric name="flee_radius" data="4"/>
  </custom>
  <include file="../models/drone_team.xml"/>
  <include file="../models/target.xml"/>
  <worldbody>
    <light name="sun" directional="true" pos="15 15 30" dir="-0.3 -0.2 -1" diffuse="0.55 0.55 0.55" castshadow="true"/>
    <light name="fill" directional="true" pos="15 15 30" dir="0.3 0.4 -1" diffuse="0.2 0.2 0.2" castshadow="false"/>
    <site name="spawn0" pos="5 5 2" size="0.2"/><site name="spawn1" pos="5.3 5 2" size="0.2"/><site name="spawn2" pos="8 5 2" size="0.2"/><site name="spawn3" pos="5 8 2" size="0.2"/><geom name="floor" type="plane" pos="15 15 0" size="16 16 0.1" material="floor"/>
    <geom name="wall_w" type="box" pos="-0.7 15 2.25" size="0.2 15.9 2.25" material="glass"/>
    <geom name="wall_e" type="box" pos="30.7 15 2.25" size="0.2 15.9 2.25" material="glass"/>
    <geom name="wall_s" type="box" pos="15 -0.7 2.25" size="15.5 0.2 2.25" material="glass"/>
    <geom name="wall_n" type="box" pos="15 30.7 2.25" size="15.5 0.2 2.25" material="glass"/>
  </worldbody>
  <keyframe>
    <key name="home" qpos="14.5 14.5 2 15.5 14.5 2 14.5 15.5 2 15.5 15.5 2" ctrl="14.5 14.5 2 15.5 14.5 2 14.5 15.5 2 15.5 15.5 2" mpos="15 25 2" mquat="1 0 0 0"/>
  </keyframe>
</mujoco>
