<!-- Light-Dark (SCENARIOS.md): an open plane, a light stripe where the robot gets position
     readings (sigma 0.1), a goal of radius 0.5 and a start mean with sigma 1. The sites give a default
     layout; the environment draws light0's x, goal0 and spawn0 per episode in the 8 x 8 m draw box
     (draw_*) by the rules of SCENARIOS.md (parameters below). As in MAGIC's LightDark, whose agent
     moves freely, nothing stops a move at the box's edge: `bounds` lie 8 m beyond it on every side,
     too far to localise against within the 60 steps (reaching a corner of them, which fixes both x
     and y, and coming back to the goal takes the whole horizon or more), so only the light reads the
     position (the goal's feedback, which ends the episode, is the other clue). The floor and the
     light stripe cover `bounds` (the stripe is lit at every y there, as MAGIC's light is). No motion
     noise; 60 steps, then timeout_reward. -->
<mujoco model="lightdark">
  <option timestep="0.002"/>
  <visual>
    <global offwidth="1920" offheight="1440"/>
    <quality shadowsize="4096" offsamples="8"/>
    <headlight ambient="0.35 0.35 0.38" diffuse="0.45 0.45 0.45" specular="0.05 0.05 0.05"/>
    <map znear="0.01" zfar="400"/>
  </visual>
  <asset>
    <texture name="sky" type="skybox" builtin="flat" rgb1="0.69 0.69 0.8" rgb2="0.69 0.69 0.8" width="32" height="32"/>
    <texture name="grid" type="2d" builtin="checker" rgb1="0.7 0.7 0.82" rgb2="0.68 0.68 0.8" mark="edge" markrgb="0.62 0.62 0.74" width="256" height="256"/>
    <material name="floor" texture="grid" texuniform="true" texrepeat="0.5 0.5" reflectance="0"/>
    <material name="obstacle" rgba="0.86 0.86 0.88 1" specular="0.1"/>
  </asset>
  <custom>
    <text name="scenario" data="lightdark"/>
    <numeric name="bounds" data="-8 -8 0 16 16 1"/>
    <numeric name="draw_xlo" data="0"/>
    <numeric name="draw_ylo" data="0"/>
    <numeric name="draw_xhi" data="8"/>
    <numeric name="draw_yhi" data="8"/>
    <numeric name="step_size" data="0.5"/>
    <numeric name="slip_prob" data="0"/>
    <numeric name="obs_noise" data="0.1"/>
    <numeric name="step_reward" data="-0.1"/>
    <numeric name="goal_reward" data="100"/>
    <numeric name="danger_reward" data="0"/>
    <numeric name="max_steps" data="60"/>
    <numeric name="discount" data="0.99"/>
    <numeric name="timeout_reward" data="-100"/>
    <numeric name="light_half_width" data="0.3"/>
    <numeric name="goal_radius" data="0.5"/>
    <numeric name="start_sigma" data="1.0"/>
    <numeric name="min_start_goal" data="4"/>
    <numeric name="min_light_offset" data="4"/>
  </custom>
  <include file="../models/robot2d.xml"/>
  <worldbody>
    <light name="sun" directional="true" pos="4 4 12" dir="-0.2 -0.3 -1" diffuse="0.6 0.6 0.6" castshadow="true"/>
    <geom name="floor" type="plane" pos="4 4 0" size="12 12 0.1" material="floor"/>
    <site name="light0" type="box" pos="6 4 0.5" size="0.3 12 0.5" rgba="0.85 0.2 0.85 0.55"/>
    <site name="goal0" type="sphere" pos="1.5 6.5 0.5" size="0.5" rgba="0.15 0.85 0.2 0.75"/>
    <site name="spawn0" type="sphere" pos="1.5 2.5 0.5" size="1" rgba="1 0.6 0.2 0.35"/>
  </worldbody>
  <keyframe>
    <key name="home" qpos="1.5 2.5" ctrl="1.5 2.5"/>
  </keyframe>
</mujoco>
