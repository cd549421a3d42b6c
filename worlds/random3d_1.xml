<!-- Random3D "random3d_1" (SCENARIOS.md), written by `ropras3 world gen random3d --obstacles 100
     --dangers 15 --landmarks 24 --seed 1 --min-goal-moves 40`: do not edit by hand. The
     lattice is the integer points of [0, 50]^2 x [0, 6] (spawn at the centre, 25 25 3); obstacles fill
     whole unit cells around lattice points, so a lattice point is either inside an obstacle or 0.25 m
     clear of every face with the 0.25 m robot box; `bounds`, the box the robot's body stays in,
     is that lattice grown by 0.5 m (the walls' inner faces). The goal's shortest danger-free path from the spawn
     is 40 moves. -->
<mujoco model="random3d_1">
  <option timestep="0.002" gravity="0 0 0"/>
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
    <material name="obstacle" rgba="0.93 0.93 0.95 1" specular="0.1"/>
    <material name="wall" rgba="0.6 0.6 0.62 1"/>
  </asset>
  <custom>
    <text name="scenario" data="navigation"/>
    <numeric name="bounds" data="-0.5 -0.5 0 50.5 50.5 6.5"/>
    <numeric name="step_size" data="1"/>
    <numeric name="slip_prob" data="0.2"/>
    <numeric name="obs_noise" data="0.1"/>
    <numeric name="step_reward" data="-0.1"/>
    <numeric name="goal_reward" data="800"/>
    <numeric name="danger_reward" data="-800"/>
    <numeric name="max_steps" data="800"/>
    <numeric name="discount" data="0.99"/>
    <numeric name="goal_path_moves" data="40"/>
  </custom>
  <include file="../models/robot3d.xml"/>
  <worldbody>
    <light name="sun" directional="true" pos="25 25 40" dir="-0.3 -0.2 -1" diffuse="0.55 0.55 0.55" castshadow="true"/>
    <light name="fill" directional="true" pos="25 25 40" dir="0.3 0.4 -1" diffuse="0.2 0.2 0.2" castshadow="false"/>
    <geom name="floor" type="plane" pos="25 25 0" size="26 26 0.1" material="floor"/>
    <geom name="wall_w" type="box" pos="-0.7 25 3.25" size="0.2 25.9 3.25" material="wall"/>
    <geom name="wall_e" type="box" pos="50.7 25 3.25" size="0.2 25.9 3.25" material="wall"/>
    <geom name="wall_s" type="box" pos="25 -0.7 3.25" size="25.5 0.2 3.25" material="wall"/>
    <geom name="wall_n" type="box" pos="25 50.7 3.25" size="25.5 0.2 3.25" material="wall"/>
    <geom name="obstacle0" type="box" pos="3.5 7.5 4.5" size="1 1 1" material="obstacle"/>
    <geom name="obstacle1" type="box" pos="46 47.5 3.25" size="1.5 1 3.25" material="obstacle"/>
    <geom name="obstacle2" type="box" pos="3 3 3.5" size="0.5 1.5 1" material="obstacle"/>
    <geom name="obstacle3" type="box" pos="10.5 20.5 1.75" size="1 1 1.75" material="obstacle"/>
    <geom name="obstacle4" type="box" pos="44 1 3.25" size="1.5 1.5 3.25" material="obstacle"/>
    <geom name="obstacle5" type="box" pos="42 12.5 1.75" size="0.5 1 1.75" material="obstacle"/>
    <geom name="obstacle6" type="box" pos="32 25 1.75" size="0.5 0.5 1.75" material="obstacle"/>
    <geom name="obstacle7" type="box" pos="20.5 47.5 1.75" size="1 1 1.75" material="obstacle"/>
    <geom name="obstacle8" type="box" pos="12 45 2.25" size="1.5 1.5 2.25" material="obstacle"/>
    <geom name="obstacle9" type="box" pos="19 34.5 4" size="1.5 1 0.5" material="obstacle"/>
    <geom name="obstacle10" type="box" pos="45.5 26 5.5" size="1 1.5 1" material="obstacle"/>
    <geom name="obstacle11" type="box" pos="41 4.5 2.25" size="0.5 1 2.25" material="obstacle"/>
    <geom name="obstacle12" type="box" pos="41.5 20 3.25" size="1 1.5 3.25" material="obstacle"/>
    <geom name="obstacle13" type="box" pos="25 15.5 3.25" size="1.5 1 3.25" material="obstacle"/>
    <geom name="obstacle14" type="box" pos="41.5 43 4.5" size="1 0.5 1" material="obstacle"/>
    <geom name="obstacle15" type="box" pos="3 8.5 3.5" size="1.5 1 1" material="obstacle"/>
    <geom name="obstacle16" type="box" pos="13.5 7 1.25" size="1 1.5 1.25" material="obstacle"/>
    <geom name="obstacle17" type="box" pos="35 36 1.25" size="1.5 0.5 1.25" material="obstacle"/>
    <geom name="obstacle18" type="box" pos="11 24 1.25" size="1.5 1.5 1.25" material="obstacle"/>
    <geom name="obstacle19" type="box" pos="49.5 7 3" size="1 0.5 0.5" material="obstacle"/>
    <geom name="obstacle20" type="box" pos="7 9 2.25" size="0.5 0.5 2.25" material="obstacle"/>
    <geom name="obstacle21" type="box" pos="20 5 2.25" size="0.5 1.5 2.25" material="obstacle"/>
    <geom name="obstacle22" type="box" pos="19 30 5" size="1.5 0.5 1.5" material="obstacle"/>
    <geom name="obstacle23" type="box" pos="45.5 14 4" size="1 0.5 1.5" material="obstacle"/>
    <geom name="obstacle24" type="box" pos="31 7 5" size="0.5 0.5 1.5" material="obstacle"/>
    <geom name="obstacle25" type="box" pos="8 11.5 6" size="0.5 1 0.5" material="obstacle"/>
    <geom name="obstacle26" type="box" pos="29 18 1.25" size="1.5 1.5 1.25" material="obstacle"/>
    <geom name="obstacle27" type="box" pos="4 37 3.5" size="1.5 0.5 1" material="obstacle"/>
    <geom name="obstacle28" type="box" pos="9.5 4.5 3" size="1 1 0.5" material="obstacle"/>
    <geom name="obstacle29" type="box" pos="13.5 14 0.75" size="1 0.5 0.75" material="obstacle"/>
    <geom name="obstacle30" type="box" pos="22.5 0 3" size="1 0.5 1.5" material="obstacle"/>
    <geom name="obstacle31" type="box" pos="13 12.5 4" size="1.5 1 0.5" material="obstacle"/>
    <geom name="obstacle32" type="box" pos="30.5 41.5 4" size="1 1 1.5" material="obstacle"/>
    <geom name="obstacle33" type="box" pos="18 41 5.5" size="1.5 1.5 1" material="obstacle"/>
    <geom name="obstacle34" type="box" pos="5.5 1.5 1.25" size="1 1 1.25" material="obstacle"/>
    <geom name="obstacle35" type="box" pos="24 22.5 2.25" size="1.5 1 2.25" material="obstacle"/>
    <geom name="obstacle36" type="box" pos="30 42.5 2.25" size="0.5 1 2.25" material="obstacle"/>
    <geom name="obstacle37" type="box" pos="10 35 1.25" size="1.5 0.5 1.25" material="obstacle"/>
    <geom name="obstacle38" type="box" pos="49 11 3.25" size="0.5 0.5 3.25" material="obstacle"/>
    <geom name="obstacle39" type="box" pos="39 23 1.75" size="1.5 0.5 1.75" material="obstacle"/>
    <geom name="obstacle40" type="box" pos="10 5 2.5" size="0.5 0.5 1" material="obstacle"/>
    <geom name="obstacle41" type="box" pos="31.5 47 1.75" size="1 0.5 1.75" material="obstacle"/>
    <geom name="obstacle42" type="box" pos="11 40.5 4" size="0.5 1 1.5" material="obstacle"/>
    <geom name="obstacle43" type="box" pos="24.5 14 3" size="1 0.5 0.5" material="obstacle"/>
    <geom name="obstacle44" type="box" pos="24 20 4.5" size="1.5 1.5 1" material="obstacle"/>
    <geom name="obstacle45" type="box" pos="26 5 5" size="0.5 0.5 0.5" material="obstacle"/>
    <geom name="obstacle46" type="box" pos="26.5 49 0.75" size="1 1.5 0.75" material="obstacle"/>
    <geom name="obstacle47" type="box" pos="35.5 3.5 4" size="1 1 0.5" material="obstacle"/>
    <geom name="obstacle48" type="box" pos="4 12 2.25" size="0.5 0.5 2.25" material="obstacle"/>
    <geom name="obstacle49" type="box" pos="34 38.5 0.75" size="1.5 1 0.75" material="obstacle"/>
    <geom name="obstacle50" type="box" pos="6.5 23 1.25" size="1 0.5 1.25" material="obstacle"/>
    <geom name="obstacle51" type="box" pos="19 8.5 2.75" size="0.5 1 2.75" material="obstacle"/>
    <geom name="obstacle52" type="box" pos="16.5 15 1.25" size="1 1.5 1.25" material="obstacle"/>
    <geom name="obstacle53" type="box" pos="25.5 47.5 2.25" size="1 1 2.25" material="obstacle"/>
    <geom name="obstacle54" type="box" pos="30.5 6 4" size="1 1.5 1.5" material="obstacle"/>
    <geom name="obstacle55" type="box" pos="44.5 34 4" size="1 0.5 1.5" material="obstacle"/>
    <geom name="obstacle56" type="box" pos="20 4.5 0.75" size="0.5 1 0.75" material="obstacle"/>
    <geom name="obstacle57" type="box" pos="42 25.5 2.75" size="0.5 1 2.75" material="obstacle"/>
    <geom name="obstacle58" type="box" pos="31 24 4" size="1.5 0.5 0.5" material="obstacle"/>
    <geom name="obstacle59" type="box" pos="28.5 8.5 5" size="1 1 0.5" material="obstacle"/>
    <geom name="obstacle60" type="box" pos="15 47 2.75" size="0.5 0.5 2.75" material="obstacle"/>
    <geom name="obstacle61" type="box" pos="36 20.5 2" size="1.5 1 0.5" material="obstacle"/>
    <geom name="obstacle62" type="box" pos="36 29 3" size="1.5 0.5 1.5" material="obstacle"/>
    <geom name="obstacle63" type="box" pos="1 28 3.5" size="1.5 0.5 1" material="obstacle"/>
    <geom name="obstacle64" type="box" pos="46 24.5 1.25" size="1.5 1 1.25" material="obstacle"/>
    <geom name="obstacle65" type="box" pos="26 39.5 2.25" size="1.5 1 2.25" material="obstacle"/>
    <geom name="obstacle66" type="box" pos="21.5 17 1.75" size="1 1.5 1.75" material="obstacle"/>
    <geom name="obstacle67" type="box" pos="46 43 1.25" size="1.5 1.5 1.25" material="obstacle"/>
    <geom name="obstacle68" type="box" pos="0 34 3.5" size="0.5 1.5 1" material="obstacle"/>
    <geom name="obstacle69" type="box" pos="49.5 39.5 3.25" size="1 1 3.25" material="obstacle"/>
    <geom name="obstacle70" type="box" pos="28 29.5 3.25" size="0.5 1 3.25" material="obstacle"/>
    <geom name="obstacle71" type="box" pos="33 5 6" size="0.5 0.5 0.5" material="obstacle"/>
    <geom name="obstacle72" type="box" pos="29 41 0.75" size="1.5 0.5 0.75" material="obstacle"/>
    <geom name="obstacle73" type="box" pos="12 25.5 2.75" size="1.5 1 2.75" material="obstacle"/>
    <geom name="obstacle74" type="box" pos="28.5 31.5 1.75" size="1 1 1.75" material="obstacle"/>
    <geom name="obstacle75" type="box" pos="49.5 38 1.75" size="1 0.5 1.75" material="obstacle"/>
    <geom name="obstacle76" type="box" pos="28 12.5 1.75" size="1.5 1 1.75" material="obstacle"/>
    <geom name="obstacle77" type="box" pos="18.5 37 3.5" size="1 0.5 1" material="obstacle"/>
    <geom name="obstacle78" type="box" pos="50 22 1.75" size="0.5 0.5 1.75" material="obstacle"/>
    <geom name="obstacle79" type="box" pos="30 7.5 3.25" size="0.5 1 3.25" material="obstacle"/>
    <geom name="obstacle80" type="box" pos="1.5 28 1.25" size="1 1.5 1.25" material="obstacle"/>
    <geom name="obstacle81" type="box" pos="0 25 2" size="0.5 1.5 0.5" material="obstacle"/>
    <geom name="obstacle82" type="box" pos="20 46 4.5" size="1.5 0.5 1" material="obstacle"/>
    <geom name="obstacle83" type="box" pos="27.5 32.5 1.25" size="1 1 1.25" material="obstacle"/>
    <geom name="obstacle84" type="box" pos="34 22 4" size="0.5 0.5 0.5" material="obstacle"/>
    <geom name="obstacle85" type="box" pos="11 35.5 3" size="0.5 1 0.5" material="obstacle"/>
    <geom name="obstacle86" type="box" pos="14 21 3.25" size="0.5 1.5 3.25" material="obstacle"/>
    <geom name="obstacle87" type="box" pos="16 11 1.25" size="0.5 0.5 1.25" material="obstacle"/>
    <geom name="obstacle88" type="box" pos="38 0.5 0.75" size="1.5 1 0.75" material="obstacle"/>
    <geom name="obstacle89" type="box" pos="10 34 4" size="0.5 1.5 1.5" material="obstacle"/>
    <geom name="obstacle90" type="box" pos="36 41.5 5.5" size="1.5 1 1" material="obstacle"/>
    <geom name="obstacle91" type="box" pos="39.5 25 1.25" size="1 1.5 1.25" material="obstacle"/>
    <geom name="obstacle92" type="box" pos="43 8 5.5" size="0.5 1.5 1" material="obstacle"/>
    <geom name="obstacle93" type="box" pos="48 3.5 4" size="0.5 1 1.5" material="obstacle"/>
    <geom name="obstacle94" type="box" pos="17 0.5 5" size="0.5 1 0.5" material="obstacle"/>
    <geom name="obstacle95" type="box" pos="3 1 5.5" size="0.5 0.5 1" material="obstacle"/>
    <geom name="obstacle96" type="box" pos="3 14 4" size="0.5 0.5 1.5" material="obstacle"/>
    <geom name="obstacle97" type="box" pos="10 7 3.25" size="0.5 1.5 3.25" material="obstacle"/>
    <geom name="obstacle98" type="box" pos="16 50 1.25" size="1.5 0.5 1.25" material="obstacle"/>
    <geom name="obstacle99" type="box" pos="48 23.5 2.25" size="0.5 1 2.25" material="obstacle"/>
    <site name="landmark0" type="box" pos="33.5 27.5 5.5" size="1 1 1" rgba="0.85 0.2 0.85 0.55"/>
    <site name="landmark1" type="box" pos="28.5 35.5 5.5" size="1 1 1" rgba="0.85 0.2 0.85 0.55"/>
    <site name="landmark2" type="box" pos="34.5 32.5 3.5" size="1 1 1" rgba="0.85 0.2 0.85 0.55"/>
    <site name="landmark3" type="box" pos="12.5 31.5 1.5" size="1 1 1" rgba="0.85 0.2 0.85 0.55"/>
    <site name="landmark4" type="box" pos="27.5 15.5 1.5" size="1 1 1" rgba="0.85 0.2 0.85 0.55"/>
    <site name="landmark5" type="box" pos="34.5 10.5 3.5" size="1 1 1" rgba="0.85 0.2 0.85 0.55"/>
    <site name="landmark6" type="box" pos="43.5 34.5 3.5" size="1 1 1" rgba="0.85 0.2 0.85 0.55"/>
    <site name="landmark7" type="box" pos="12.5 33.5 1.5" size="1 1 1" rgba="0.85 0.2 0.85 0.55"/>
    <site name="landmark8" type="box" pos="20.5 31.5 5.5" size="1 1 1" rgba="0.85 0.2 0.85 0.55"/>
    <site name="landmark9" type="box" pos="44.5 4.5 3.5" size="1 1 1" rgba="0.85 0.2 0.85 0.55"/>
    <site name="landmark10" type="box" pos="6.5 13.5 2.5" size="1 1 1" rgba="0.85 0.2 0.85 0.55"/>
    <site name="landmark11" type="box" pos="36.5 23.5 5.5" size="1 1 1" rgba="0.85 0.2 0.85 0.55"/>
    <site name="landmark12" type="box" pos="6.5 24.5 2.5" size="1 1 1" rgba="0.85 0.2 0.85 0.55"/>
    <site name="landmark13" type="box" pos="17.5 32.5 2.5" size="1 1 1" rgba="0.85 0.2 0.85 0.55"/>
    <site name="landmark14" type="box" pos="28.5 36.5 4.5" size="1 1 1" rgba="0.85 0.2 0.85 0.55"/>
    <site name="landmark15" type="box" pos="2.5 18.5 5.5" size="1 1 1" rgba="0.85 0.2 0.85 0.55"/>
    <site name="landmark16" type="box" pos="2.5 31.5 3.5" size="1 1 1" rgba="0.85 0.2 0.85 0.55"/>
    <site name="landmark17" type="box" pos="24.5 2.5 3.5" size="1 1 1" rgba="0.85 0.2 0.85 0.55"/>
    <site name="landmark18" type="box" pos="16.5 35.5 3.5" size="1 1 1" rgba="0.85 0.2 0.85 0.55"/>
    <site name="landmark19" type="box" pos="17.5 22.5 5.5" size="1 1 1" rgba="0.85 0.2 0.85 0.55"/>
    <site name="landmark20" type="box" pos="1.5 0.5 3.5" size="1 1 1" rgba="0.85 0.2 0.85 0.55"/>
    <site name="landmark21" type="box" pos="17.5 0.5 4.5" size="1 1 1" rgba="0.85 0.2 0.85 0.55"/>
    <site name="landmark22" type="box" pos="36.5 43.5 3.5" size="1 1 1" rgba="0.85 0.2 0.85 0.55"/>
    <site name="landmark23" type="box" pos="7.5 5.5 1.5" size="1 1 1" rgba="0.85 0.2 0.85 0.55"/>
    <site name="danger0" type="box" pos="2 45.5 2" size="0.5 1 0.5" rgba="0.9 0.22 0.22 0.55"/>
    <site name="danger1" type="box" pos="34.5 10.5 5" size="1 1 0.5" rgba="0.9 0.22 0.22 0.55"/>
    <site name="danger2" type="box" pos="13.5 12 1" size="1 0.5 0.5" rgba="0.9 0.22 0.22 0.55"/>
    <site name="danger3" type="box" pos="34 15 1" size="0.5 0.5 0.5" rgba="0.9 0.22 0.22 0.55"/>
    <site name="danger4" type="box" pos="17 5.5 5" size="0.5 1 0.5" rgba="0.9 0.22 0.22 0.55"/>
    <site name="danger5" type="box" pos="11.5 24 5.5" size="1 0.5 1" rgba="0.9 0.22 0.22 0.55"/>
    <site name="danger6" type="box" pos="18.5 30.5 1.5" size="1 1 1" rgba="0.9 0.22 0.22 0.55"/>
    <site name="danger7" type="box" pos="44.5 43 2" size="1 0.5 0.5" rgba="0.9 0.22 0.22 0.55"/>
    <site name="danger8" type="box" pos="23.5 8.5 3" size="1 1 0.5" rgba="0.9 0.22 0.22 0.55"/>
    <site name="danger9" type="box" pos="2.5 45 3.5" size="1 0.5 1" rgba="0.9 0.22 0.22 0.55"/>
    <site name="danger10" type="box" pos="9 34.5 5.5" size="0.5 1 1" rgba="0.9 0.22 0.22 0.55"/>
    <site name="danger11" type="box" pos="26.5 21 4" size="1 0.5 0.5" rgba="0.9 0.22 0.22 0.55"/>
    <site name="danger12" type="box" pos="38 12 2.5" size="0.5 0.5 1" rgba="0.9 0.22 0.22 0.55"/>
    <site name="danger13" type="box" pos="9 13.5 5.5" size="0.5 1 1" rgba="0.9 0.22 0.22 0.55"/>
    <site name="danger14" type="box" pos="9.5 25.5 2" size="1 1 0.5" rgba="0.9 0.22 0.22 0.55"/>
    <site name="spawn0" type="sphere" pos="25 25 3" size="0.35" rgba="1 0.6 0.2 0.6"/>
    <site name="goal0" type="sphere" pos="1 9 3" size="0.5" rgba="0.15 0.85 0.2 0.75"/>
  </worldbody>
  <keyframe>
    <key name="home" qpos="25 25 3" ctrl="25 25 3"/>
  </keyframe>
</mujoco>
