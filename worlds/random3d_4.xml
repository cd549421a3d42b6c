<!-- Random3D "random3d_4" (SCENARIOS.md), written by `ropras3 world gen random3d --obstacles 400
     --dangers 5 --landmarks 24 --seed 4 --min-goal-moves 40`: do not edit by hand. The
     lattice is the integer points of [0, 50]^2 x [0, 6] (spawn at the centre, 25 25 3); obstacles fill
     whole unit cells around lattice points, so a lattice point is either inside an obstacle or 0.25 m
     clear of every face with the 0.25 m robot box; `bounds`, the box the robot's body stays in,
     is that lattice grown by 0.5 m (the walls' inner faces). The goal's shortest danger-free path from the spawn
     is 41 moves. -->
<mujoco model="random3d_4">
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
    <numeric name="goal_path_moves" data="41"/>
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
    <geom name="obstacle0" type="box" pos="30 11.5 3.25" size="1.5 1 3.25" material="obstacle"/>
    <geom name="obstacle1" type="box" pos="47.5 1 2.75" size="1 0.5 2.75" material="obstacle"/>
    <geom name="obstacle2" type="box" pos="7.5 22 2.25" size="1 1.5 2.25" material="obstacle"/>
    <geom name="obstacle3" type="box" pos="34 3 4.5" size="1.5 0.5 1" material="obstacle"/>
    <geom name="obstacle4" type="box" pos="27.5 45 6" size="1 0.5 0.5" material="obstacle"/>
    <geom name="obstacle5" type="box" pos="46 10 2.25" size="0.5 0.5 2.25" material="obstacle"/>
    <geom name="obstacle6" type="box" pos="37.5 25 1.75" size="1 0.5 1.75" material="obstacle"/>
    <geom name="obstacle7" type="box" pos="0 26.5 5.5" size="0.5 1 1" material="obstacle"/>
    <geom name="obstacle8" type="box" pos="14 41 0.75" size="0.5 1.5 0.75" material="obstacle"/>
    <geom name="obstacle9" type="box" pos="25 7 1.25" size="1.5 0.5 1.25" material="obstacle"/>
    <geom name="obstacle10" type="box" pos="31 2 3.5" size="1.5 1.5 1" material="obstacle"/>
    <geom name="obstacle11" type="box" pos="43 14 3.25" size="0.5 1.5 3.25" material="obstacle"/>
    <geom name="obstacle12" type="box" pos="33 11 2.75" size="1.5 1.5 2.75" material="obstacle"/>
    <geom name="obstacle13" type="box" pos="17 9 1.25" size="0.5 0.5 1.25" material="obstacle"/>
    <geom name="obstacle14" type="box" pos="6 47 5" size="1.5 0.5 0.5" material="obstacle"/>
    <geom name="obstacle15" type="box" pos="15 15.5 1.75" size="1.5 1 1.75" material="obstacle"/>
    <geom name="obstacle16" type="box" pos="40 27.5 3" size="1.5 1 0.5" material="obstacle"/>
    <geom name="obstacle17" type="box" pos="42 39 2.75" size="0.5 1.5 2.75" material="obstacle"/>
    <geom name="obstacle18" type="box" pos="9 16 3" size="0.5 1.5 1.5" material="obstacle"/>
    <geom name="obstacle19" type="box" pos="34.5 11 3" size="1 0.5 1.5" material="obstacle"/>
    <geom name="obstacle20" type="box" pos="16 26 6" size="0.5 1.5 0.5" material="obstacle"/>
    <geom name="obstacle21" type="box" pos="7 49 1.75" size="1.5 0.5 1.75" material="obstacle"/>
    <geom name="obstacle22" type="box" pos="39 25.5 3.25" size="1.5 1 3.25" material="obstacle"/>
    <geom name="obstacle23" type="box" pos="21 25 2.5" size="0.5 1.5 1" material="obstacle"/>
    <geom name="obstacle24" type="box" pos="28 42 0.75" size="0.5 0.5 0.75" material="obstacle"/>
    <geom name="obstacle25" type="box" pos="45 21 0.75" size="0.5 1.5 0.75" material="obstacle"/>
    <geom name="obstacle26" type="box" pos="20 2 3.25" size="0.5 0.5 3.25" material="obstacle"/>
    <geom name="obstacle27" type="box" pos="33 30 0.75" size="1.5 1.5 0.75" material="obstacle"/>
    <geom name="obstacle28" type="box" pos="1.5 28 1.75" size="1 0.5 1.75" material="obstacle"/>
    <geom name="obstacle29" type="box" pos="34 45 5" size="1.5 0.5 1.5" material="obstacle"/>
    <geom name="obstacle30" type="box" pos="29.5 12.5 1.25" size="1 1 1.25" material="obstacle"/>
    <geom name="obstacle31" type="box" pos="27 3.5 6" size="0.5 1 0.5" material="obstacle"/>
    <geom name="obstacle32" type="box" pos="30 7 2.25" size="1.5 1.5 2.25" material="obstacle"/>
    <geom name="obstacle33" type="box" pos="29 26 0.75" size="1.5 0.5 0.75" material="obstacle"/>
    <geom name="obstacle34" type="box" pos="31.5 39 4" size="1 0.5 0.5" material="obstacle"/>
    <geom name="obstacle35" type="box" pos="15 30 2.75" size="1.5 0.5 2.75" material="obstacle"/>
    <geom name="obstacle36" type="box" pos="9 38 4" size="1.5 0.5 1.5" material="obstacle"/>
    <geom name="obstacle37" type="box" pos="11 6.5 1.75" size="1.5 1 1.75" material="obstacle"/>
    <geom name="obstacle38" type="box" pos="20.5 20.5 1.25" size="1 1 1.25" material="obstacle"/>
    <geom name="obstacle39" type="box" pos="1.5 42.5 1.75" size="1 1 1.75" material="obstacle"/>
    <geom name="obstacle40" type="box" pos="11.5 17.5 3" size="1 1 1.5" material="obstacle"/>
    <geom name="obstacle41" type="box" pos="9 24.5 1.75" size="1.5 1 1.75" material="obstacle"/>
    <geom name="obstacle42" type="box" pos="30.5 10 0.75" size="1 0.5 0.75" material="obstacle"/>
    <geom name="obstacle43" type="box" pos="2.5 39 2" size="1 0.5 0.5" material="obstacle"/>
    <geom name="obstacle44" type="box" pos="12.5 21.5 2.75" size="1 1 2.75" material="obstacle"/>
    <geom name="obstacle45" type="box" pos="44.5 27 4.5" size="1 1.5 1" material="obstacle"/>
    <geom name="obstacle46" type="box" pos="9 9.5 1.75" size="1.5 1 1.75" material="obstacle"/>
    <geom name="obstacle47" type="box" pos="33.5 29 1.25" size="1 1.5 1.25" material="obstacle"/>
    <geom name="obstacle48" type="box" pos="50 10 5.5" size="0.5 1.5 1" material="obstacle"/>
    <geom name="obstacle49" type="box" pos="24 26 0.75" size="0.5 1.5 0.75" material="obstacle"/>
    <geom name="obstacle50" type="box" pos="48 22.5 2.25" size="0.5 1 2.25" material="obstacle"/>
    <geom name="obstacle51" type="box" pos="0 5.5 2.25" size="0.5 1 2.25" material="obstacle"/>
    <geom name="obstacle52" type="box" pos="29 31.5 1.75" size="1.5 1 1.75" material="obstacle"/>
    <geom name="obstacle53" type="box" pos="11 42.5 1.75" size="0.5 1 1.75" material="obstacle"/>
    <geom name="obstacle54" type="box" pos="40 27.5 3.25" size="1.5 1 3.25" material="obstacle"/>
    <geom name="obstacle55" type="box" pos="5 44 1.75" size="1.5 0.5 1.75" material="obstacle"/>
    <geom name="obstacle56" type="box" pos="4 11.5 3" size="1.5 1 0.5" material="obstacle"/>
    <geom name="obstacle57" type="box" pos="28.5 6 1.25" size="1 1.5 1.25" material="obstacle"/>
    <geom name="obstacle58" type="box" pos="29 20 0.75" size="0.5 0.5 0.75" material="obstacle"/>
    <geom name="obstacle59" type="box" pos="24.5 14.5 2.75" size="1 1 2.75" material="obstacle"/>
    <geom name="obstacle60" type="box" pos="9.5 45 0.75" size="1 1.5 0.75" material="obstacle"/>
    <geom name="obstacle61" type="box" pos="18.5 35 2" size="1 1.5 0.5" material="obstacle"/>
    <geom name="obstacle62" type="box" pos="24 1 5" size="0.5 0.5 1.5" material="obstacle"/>
    <geom name="obstacle63" type="box" pos="24.5 49.5 2.25" size="1 1 2.25" material="obstacle"/>
    <geom name="obstacle64" type="box" pos="2.5 26 1.75" size="1 0.5 1.75" material="obstacle"/>
    <geom name="obstacle65" type="box" pos="46 35.5 5.5" size="0.5 1 1" material="obstacle"/>
    <geom name="obstacle66" type="box" pos="14 0.5 3.25" size="1.5 1 3.25" material="obstacle"/>
    <geom name="obstacle67" type="box" pos="48 49 4" size="0.5 1.5 1.5" material="obstacle"/>
    <geom name="obstacle68" type="box" pos="17 39 3.25" size="1.5 0.5 3.25" material="obstacle"/>
    <geom name="obstacle69" type="box" pos="20 26 2.75" size="0.5 1.5 2.75" material="obstacle"/>
    <geom name="obstacle70" type="box" pos="30 49 1.75" size="0.5 0.5 1.75" material="obstacle"/>
    <geom name="obstacle71" type="box" pos="11 21 2.75" size="0.5 1.5 2.75" material="obstacle"/>
    <geom name="obstacle72" type="box" pos="23.5 5 2.75" size="1 1.5 2.75" material="obstacle"/>
    <geom name="obstacle73" type="box" pos="42.5 14 2.75" size="1 0.5 2.75" material="obstacle"/>
    <geom name="obstacle74" type="box" pos="41.5 13.5 1.25" size="1 1 1.25" material="obstacle"/>
    <geom name="obstacle75" type="box" pos="40.5 11 5" size="1 1.5 0.5" material="obstacle"/>
    <geom name="obstacle76" type="box" pos="23 33 2.75" size="1.5 0.5 2.75" material="obstacle"/>
    <geom name="obstacle77" type="box" pos="42 48.5 3.25" size="0.5 1 3.25" material="obstacle"/>
    <geom name="obstacle78" type="box" pos="18 8 2.75" size="0.5 1.5 2.75" material="obstacle"/>
    <geom name="obstacle79" type="box" pos="43 30.5 1.75" size="0.5 1 1.75" material="obstacle"/>
    <geom name="obstacle80" type="box" pos="39 4 2.75" size="1.5 0.5 2.75" material="obstacle"/>
    <geom name="obstacle81" type="box" pos="13 35.5 0.75" size="0.5 1 0.75" material="obstacle"/>
    <geom name="obstacle82" type="box" pos="28.5 21 2.5" size="1 0.5 1" material="obstacle"/>
    <geom name="obstacle83" type="box" pos="16 15.5 2.25" size="1.5 1 2.25" material="obstacle"/>
    <geom name="obstacle84" type="box" pos="28.5 36 6" size="1 1.5 0.5" material="obstacle"/>
    <geom name="obstacle85" type="box" pos="46 33 2.75" size="0.5 1.5 2.75" material="obstacle"/>
    <geom name="obstacle86" type="box" pos="9.5 21 4" size="1 0.5 0.5" material="obstacle"/>
    <geom name="obstacle87" type="box" pos="6 6.5 5" size="1.5 1 1.5" material="obstacle"/>
    <geom name="obstacle88" type="box" pos="35 48 2.75" size="0.5 1.5 2.75" material="obstacle"/>
    <geom name="obstacle89" type="box" pos="6 11.5 0.75" size="0.5 1 0.75" material="obstacle"/>
    <geom name="obstacle90" type="box" pos="29.5 44 1.25" size="1 0.5 1.25" material="obstacle"/>
    <geom name="obstacle91" type="box" pos="26 40 2.25" size="1.5 1.5 2.25" material="obstacle"/>
    <geom name="obstacle92" type="box" pos="38 10 1.75" size="1.5 0.5 1.75" material="obstacle"/>
    <geom name="obstacle93" type="box" pos="20 43 2.25" size="1.5 0.5 2.25" material="obstacle"/>
    <geom name="obstacle94" type="box" pos="5.5 6 2.75" size="1 0.5 2.75" material="obstacle"/>
    <geom name="obstacle95" type="box" pos="0.5 27.5 3.25" size="1 1 3.25" material="obstacle"/>
    <geom name="obstacle96" type="box" pos="46 27 3" size="1.5 1.5 1.5" material="obstacle"/>
    <geom name="obstacle97" type="box" pos="13 49 2.75" size="1.5 0.5 2.75" material="obstacle"/>
    <geom name="obstacle98" type="box" pos="11.5 14 0.75" size="1 0.5 0.75" material="obstacle"/>
    <geom name="obstacle99" type="box" pos="10.5 36.5 0.75" size="1 1 0.75" material="obstacle"/>
    <geom name="obstacle100" type="box" pos="45.5 49 1.75" size="1 1.5 1.75" material="obstacle"/>
    <geom name="obstacle101" type="box" pos="25 36 1.25" size="0.5 0.5 1.25" material="obstacle"/>
    <geom name="obstacle102" type="box" pos="36.5 34 0.75" size="1 1.5 0.75" material="obstacle"/>
    <geom name="obstacle103" type="box" pos="38 33.5 1.25" size="0.5 1 1.25" material="obstacle"/>
    <geom name="obstacle104" type="box" pos="3 34 2.75" size="0.5 1.5 2.75" material="obstacle"/>
    <geom name="obstacle105" type="box" pos="34.5 40 2.5" size="1 0.5 1" material="obstacle"/>
    <geom name="obstacle106" type="box" pos="39.5 23 5" size="1 1.5 1.5" material="obstacle"/>
    <geom name="obstacle107" type="box" pos="28 24.5 2.75" size="0.5 1 2.75" material="obstacle"/>
    <geom name="obstacle108" type="box" pos="28 6.5 6" size="1.5 1 0.5" material="obstacle"/>
    <geom name="obstacle109" type="box" pos="13 21.5 1.25" size="1.5 1 1.25" material="obstacle"/>
    <geom name="obstacle110" type="box" pos="38.5 11 1.75" size="1 0.5 1.75" material="obstacle"/>
    <geom name="obstacle111" type="box" pos="27.5 7.5 5" size="1 1 0.5" material="obstacle"/>
    <geom name="obstacle112" type="box" pos="15.5 43 2.75" size="1 0.5 2.75" material="obstacle"/>
    <geom name="obstacle113" type="box" pos="2.5 39 2.5" size="1 0.5 1" material="obstacle"/>
    <geom name="obstacle114" type="box" pos="15 1 2.25" size="0.5 1.5 2.25" material="obstacle"/>
    <geom name="obstacle115" type="box" pos="40 20.5 3.25" size="0.5 1 3.25" material="obstacle"/>
    <geom name="obstacle116" type="box" pos="37 0.5 2.75" size="1.5 1 2.75" material="obstacle"/>
    <geom name="obstacle117" type="box" pos="41.5 22 2" size="1 1.5 0.5" material="obstacle"/>
    <geom name="obstacle118" type="box" pos="29 10.5 5" size="0.5 1 0.5" material="obstacle"/>
    <geom name="obstacle119" type="box" pos="10.5 28.5 0.75" size="1 1 0.75" material="obstacle"/>
    <geom name="obstacle120" type="box" pos="2 18.5 0.75" size="0.5 1 0.75" material="obstacle"/>
    <geom name="obstacle121" type="box" pos="2 48 1.25" size="0.5 1.5 1.25" material="obstacle"/>
    <geom name="obstacle122" type="box" pos="35.5 17 2.25" size="1 0.5 2.25" material="obstacle"/>
    <geom name="obstacle123" type="box" pos="17.5 10.5 5" size="1 1 1.5" material="obstacle"/>
    <geom name="obstacle124" type="box" pos="28 1 3" size="0.5 0.5 0.5" material="obstacle"/>
    <geom name="obstacle125" type="box" pos="33.5 10 3.5" size="1 0.5 1" material="obstacle"/>
    <geom name="obstacle126" type="box" pos="26.5 45.5 4.5" size="1 1 1" material="obstacle"/>
    <geom name="obstacle127" type="box" pos="49 11 1.75" size="1.5 0.5 1.75" material="obstacle"/>
    <geom name="obstacle128" type="box" pos="24 20.5 1.75" size="1.5 1 1.75" material="obstacle"/>
    <geom name="obstacle129" type="box" pos="4.5 49 5" size="1 0.5 1.5" material="obstacle"/>
    <geom name="obstacle130" type="box" pos="49.5 43 2.25" size="1 0.5 2.25" material="obstacle"/>
    <geom name="obstacle131" type="box" pos="16.5 1 2" size="1 1.5 0.5" material="obstacle"/>
    <geom name="obstacle132" type="box" pos="42 49.5 1.75" size="1.5 1 1.75" material="obstacle"/>
    <geom name="obstacle133" type="box" pos="41.5 40 1.75" size="1 0.5 1.75" material="obstacle"/>
    <geom name="obstacle134" type="box" pos="14 48 2.75" size="0.5 1.5 2.75" material="obstacle"/>
    <geom name="obstacle135" type="box" pos="15.5 7 5" size="1 1.5 0.5" material="obstacle"/>
    <geom name="obstacle136" type="box" pos="24 21 4" size="1.5 1.5 0.5" material="obstacle"/>
    <geom name="obstacle137" type="box" pos="24 30 5.5" size="0.5 1.5 1" material="obstacle"/>
    <geom name="obstacle138" type="box" pos="22 40 1.25" size="1.5 1.5 1.25" material="obstacle"/>
    <geom name="obstacle139" type="box" pos="47.5 45 2.75" size="1 1.5 2.75" material="obstacle"/>
    <geom name="obstacle140" type="box" pos="1 22.5 1.25" size="0.5 1 1.25" material="obstacle"/>
    <geom name="obstacle141" type="box" pos="11 25 3.25" size="0.5 1.5 3.25" material="obstacle"/>
    <geom name="obstacle142" type="box" pos="14 49 2.75" size="1.5 0.5 2.75" material="obstacle"/>
    <geom name="obstacle143" type="box" pos="43 17 5.5" size="1.5 0.5 1" material="obstacle"/>
    <geom name="obstacle144" type="box" pos="27 14 0.75" size="1.5 1.5 0.75" material="obstacle"/>
    <geom name="obstacle145" type="box" pos="36 43.5 1.75" size="0.5 1 1.75" material="obstacle"/>
    <geom name="obstacle146" type="box" pos="22.5 41 2.5" size="1 1.5 1" material="obstacle"/>
    <geom name="obstacle147" type="box" pos="41.5 45.5 0.75" size="1 1 0.75" material="obstacle"/>
    <geom name="obstacle148" type="box" pos="28 35 1.75" size="1.5 0.5 1.75" material="obstacle"/>
    <geom name="obstacle149" type="box" pos="5 12 5" size="1.5 1.5 1.5" material="obstacle"/>
    <geom name="obstacle150" type="box" pos="3 33 2.25" size="0.5 1.5 2.25" material="obstacle"/>
    <geom name="obstacle151" type="box" pos="21.5 5 4.5" size="1 0.5 1" material="obstacle"/>
    <geom name="obstacle152" type="box" pos="1.5 5.5 1.75" size="1 1 1.75" material="obstacle"/>
    <geom name="obstacle153" type="box" pos="30 1 0.75" size="0.5 1.5 0.75" material="obstacle"/>
    <geom name="obstacle154" type="box" pos="7 5.5 6" size="1.5 1 0.5" material="obstacle"/>
    <geom name="obstacle155" type="box" pos="34 9.5 1.25" size="1.5 1 1.25" material="obstacle"/>
    <geom name="obstacle156" type="box" pos="5 48 1.75" size="0.5 1.5 1.75" material="obstacle"/>
    <geom name="obstacle157" type="box" pos="29.5 13.5 5" size="1 1 1.5" material="obstacle"/>
    <geom name="obstacle158" type="box" pos="7 13.5 5" size="1.5 1 0.5" material="obstacle"/>
    <geom name="obstacle159" type="box" pos="42 23 2.25" size="1.5 1.5 2.25" material="obstacle"/>
    <geom name="obstacle160" type="box" pos="46.5 36 0.75" size="1 0.5 0.75" material="obstacle"/>
    <geom name="obstacle161" type="box" pos="21 12 2.25" size="0.5 0.5 2.25" material="obstacle"/>
    <geom name="obstacle162" type="box" pos="40.5 39.5 0.75" size="1 1 0.75" material="obstacle"/>
    <geom name="obstacle163" type="box" pos="23.5 49.5 2" size="1 1 0.5" material="obstacle"/>
    <geom name="obstacle164" type="box" pos="36 30 1.75" size="0.5 0.5 1.75" material="obstacle"/>
    <geom name="obstacle165" type="box" pos="47 40 3" size="1.5 0.5 0.5" material="obstacle"/>
    <geom name="obstacle166" type="box" pos="17.5 43.5 1.75" size="1 1 1.75" material="obstacle"/>
    <geom name="obstacle167" type="box" pos="47 9 0.75" size="1.5 0.5 0.75" material="obstacle"/>
    <geom name="obstacle168" type="box" pos="24 31 2.25" size="1.5 1.5 2.25" material="obstacle"/>
    <geom name="obstacle169" type="box" pos="40.5 42.5 3" size="1 1 1.5" material="obstacle"/>
    <geom name="obstacle170" type="box" pos="18 40 3" size="0.5 0.5 0.5" material="obstacle"/>
    <geom name="obstacle171" type="box" pos="48.5 43 3" size="1 1.5 0.5" material="obstacle"/>
    <geom name="obstacle172" type="box" pos="37.5 8 2.25" size="1 1.5 2.25" material="obstacle"/>
    <geom name="obstacle173" type="box" pos="16.5 35 3.5" size="1 0.5 1" material="obstacle"/>
    <geom name="obstacle174" type="box" pos="26 4 1.25" size="0.5 1.5 1.25" material="obstacle"/>
    <geom name="obstacle175" type="box" pos="43 47 2.75" size="0.5 0.5 2.75" material="obstacle"/>
    <geom name="obstacle176" type="box" pos="8 17 3" size="1.5 1.5 0.5" material="obstacle"/>
    <geom name="obstacle177" type="box" pos="39 35.5 1.75" size="1.5 1 1.75" material="obstacle"/>
    <geom name="obstacle178" type="box" pos="11.5 11 0.75" size="1 0.5 0.75" material="obstacle"/>
    <geom name="obstacle179" type="box" pos="15 38 1.75" size="1.5 1.5 1.75" material="obstacle"/>
    <geom name="obstacle180" type="box" pos="3 35 2.25" size="0.5 1.5 2.25" material="obstacle"/>
    <geom name="obstacle181" type="box" pos="32 18 0.75" size="0.5 0.5 0.75" material="obstacle"/>
    <geom name="obstacle182" type="box" pos="16.5 10 0.75" size="1 0.5 0.75" material="obstacle"/>
    <geom name="obstacle183" type="box" pos="28 46.5 2.25" size="1.5 1 2.25" material="obstacle"/>
    <geom name="obstacle184" type="box" pos="39.5 19 5" size="1 0.5 1.5" material="obstacle"/>
    <geom name="obstacle185" type="box" pos="20 34 1.25" size="0.5 0.5 1.25" material="obstacle"/>
    <geom name="obstacle186" type="box" pos="2 16 5.5" size="0.5 1.5 1" material="obstacle"/>
    <geom name="obstacle187" type="box" pos="14 25 2.25" size="0.5 0.5 2.25" material="obstacle"/>
    <geom name="obstacle188" type="box" pos="46 19 0.75" size="0.5 1.5 0.75" material="obstacle"/>
    <geom name="obstacle189" type="box" pos="44 3 3.25" size="0.5 0.5 3.25" material="obstacle"/>
    <geom name="obstacle190" type="box" pos="20 16 4.5" size="1.5 0.5 1" material="obstacle"/>
    <geom name="obstacle191" type="box" pos="44.5 2 2.75" size="1 1.5 2.75" material="obstacle"/>
    <geom name="obstacle192" type="box" pos="28 45.5 1.25" size="0.5 1 1.25" material="obstacle"/>
    <geom name="obstacle193" type="box" pos="1 43 1.75" size="1.5 1.5 1.75" material="obstacle"/>
    <geom name="obstacle194" type="box" pos="26 27 2" size="1.5 0.5 0.5" material="obstacle"/>
    <geom name="obstacle195" type="box" pos="33 29 2.25" size="0.5 1.5 2.25" material="obstacle"/>
    <geom name="obstacle196" type="box" pos="45 19 2.75" size="1.5 1.5 2.75" material="obstacle"/>
    <geom name="obstacle197" type="box" pos="5 6.5 6" size="1.5 1 0.5" material="obstacle"/>
    <geom name="obstacle198" type="box" pos="47.5 42.5 4" size="1 1 1.5" material="obstacle"/>
    <geom name="obstacle199" type="box" pos="20 38.5 1.75" size="1.5 1 1.75" material="obstacle"/>
    <geom name="obstacle200" type="box" pos="39 7 3.25" size="1.5 0.5 3.25" material="obstacle"/>
    <geom name="obstacle201" type="box" pos="48 6.5 0.75" size="0.5 1 0.75" material="obstacle"/>
    <geom name="obstacle202" type="box" pos="44 16 1.25" size="0.5 1.5 1.25" material="obstacle"/>
    <geom name="obstacle203" type="box" pos="4 49 0.75" size="1.5 1.5 0.75" material="obstacle"/>
    <geom name="obstacle204" type="box" pos="8 0 0.75" size="0.5 0.5 0.75" material="obstacle"/>
    <geom name="obstacle205" type="box" pos="36.5 27 2.25" size="1 0.5 2.25" material="obstacle"/>
    <geom name="obstacle206" type="box" pos="9 35.5 2" size="0.5 1 0.5" material="obstacle"/>
    <geom name="obstacle207" type="box" pos="42 40 3.5" size="1.5 1.5 1" material="obstacle"/>
    <geom name="obstacle208" type="box" pos="27 44 2.75" size="1.5 1.5 2.75" material="obstacle"/>
    <geom name="obstacle209" type="box" pos="4 10.5 1.25" size="1.5 1 1.25" material="obstacle"/>
    <geom name="obstacle210" type="box" pos="43 50 3.25" size="1.5 0.5 3.25" material="obstacle"/>
    <geom name="obstacle211" type="box" pos="19 13 2.75" size="0.5 1.5 2.75" material="obstacle"/>
    <geom name="obstacle212" type="box" pos="5 20.5 4" size="0.5 1 1.5" material="obstacle"/>
    <geom name="obstacle213" type="box" pos="5 8 0.75" size="1.5 1.5 0.75" material="obstacle"/>
    <geom name="obstacle214" type="box" pos="50 0.5 5.5" size="0.5 1 1" material="obstacle"/>
    <geom name="obstacle215" type="box" pos="27.5 13 2.25" size="1 1.5 2.25" material="obstacle"/>
    <geom name="obstacle216" type="box" pos="7.5 23 3.5" size="1 0.5 1" material="obstacle"/>
    <geom name="obstacle217" type="box" pos="17 11 2.75" size="0.5 1.5 2.75" material="obstacle"/>
    <geom name="obstacle218" type="box" pos="37 29.5 3.25" size="0.5 1 3.25" material="obstacle"/>
    <geom name="obstacle219" type="box" pos="39 36 3.5" size="1.5 1.5 1" material="obstacle"/>
    <geom name="obstacle220" type="box" pos="21 6 5.5" size="1.5 1.5 1" material="obstacle"/>
    <geom name="obstacle221" type="box" pos="40 41 1.75" size="1.5 1.5 1.75" material="obstacle"/>
    <geom name="obstacle222" type="box" pos="28 14 2.25" size="1.5 0.5 2.25" material="obstacle"/>
    <geom name="obstacle223" type="box" pos="21.5 3 0.75" size="1 1.5 0.75" material="obstacle"/>
    <geom name="obstacle224" type="box" pos="40 24 1.25" size="0.5 0.5 1.25" material="obstacle"/>
    <geom name="obstacle225" type="box" pos="38.5 10 1.25" size="1 1.5 1.25" material="obstacle"/>
    <geom name="obstacle226" type="box" pos="11 2 4" size="1.5 0.5 0.5" material="obstacle"/>
    <geom name="obstacle227" type="box" pos="42 13 1.75" size="0.5 0.5 1.75" material="obstacle"/>
    <geom name="obstacle228" type="box" pos="22 10 0.75" size="1.5 0.5 0.75" material="obstacle"/>
    <geom name="obstacle229" type="box" pos="16.5 26 2.25" size="1 0.5 2.25" material="obstacle"/>
    <geom name="obstacle230" type="box" pos="42 2 1.75" size="1.5 1.5 1.75" material="obstacle"/>
    <geom name="obstacle231" type="box" pos="33.5 40 1.75" size="1 1.5 1.75" material="obstacle"/>
    <geom name="obstacle232" type="box" pos="12 27 0.75" size="1.5 0.5 0.75" material="obstacle"/>
    <geom name="obstacle233" type="box" pos="5 35 1.75" size="0.5 1.5 1.75" material="obstacle"/>
    <geom name="obstacle234" type="box" pos="2.5 44 5.5" size="1 1.5 1" material="obstacle"/>
    <geom name="obstacle235" type="box" pos="48.5 49 1.75" size="1 0.5 1.75" material="obstacle"/>
    <geom name="obstacle236" type="box" pos="47 6 1.25" size="0.5 0.5 1.25" material="obstacle"/>
    <geom name="obstacle237" type="box" pos="1.5 18.5 4.5" size="1 1 1" material="obstacle"/>
    <geom name="obstacle238" type="box" pos="35 25 1.25" size="0.5 0.5 1.25" material="obstacle"/>
    <geom name="obstacle239" type="box" pos="36.5 14 1.75" size="1 0.5 1.75" material="obstacle"/>
    <geom name="obstacle240" type="box" pos="36 33.5 3.25" size="1.5 1 3.25" material="obstacle"/>
    <geom name="obstacle241" type="box" pos="4 27 5" size="0.5 0.5 1.5" material="obstacle"/>
    <geom name="obstacle242" type="box" pos="0.5 38 2.75" size="1 0.5 2.75" material="obstacle"/>
    <geom name="obstacle243" type="box" pos="7 21 4" size="1.5 0.5 0.5" material="obstacle"/>
    <geom name="obstacle244" type="box" pos="42.5 32 1.75" size="1 1.5 1.75" material="obstacle"/>
    <geom name="obstacle245" type="box" pos="21 15 2.25" size="0.5 1.5 2.25" material="obstacle"/>
    <geom name="obstacle246" type="box" pos="48.5 10.5 2" size="1 1 0.5" material="obstacle"/>
    <geom name="obstacle247" type="box" pos="3 5 1.25" size="1.5 0.5 1.25" material="obstacle"/>
    <geom name="obstacle248" type="box" pos="26 36 2.5" size="1.5 0.5 1" material="obstacle"/>
    <geom name="obstacle249" type="box" pos="24 42 2" size="1.5 1.5 0.5" material="obstacle"/>
    <geom name="obstacle250" type="box" pos="25 47 1.75" size="0.5 1.5 1.75" material="obstacle"/>
    <geom name="obstacle251" type="box" pos="31 26 1.75" size="0.5 0.5 1.75" material="obstacle"/>
    <geom name="obstacle252" type="box" pos="4.5 26 3.25" size="1 1.5 3.25" material="obstacle"/>
    <geom name="obstacle253" type="box" pos="45 37 0.75" size="1.5 0.5 0.75" material="obstacle"/>
    <geom name="obstacle254" type="box" pos="15 47 2.75" size="0.5 1.5 2.75" material="obstacle"/>
    <geom name="obstacle255" type="box" pos="42.5 48 3" size="1 0.5 1.5" material="obstacle"/>
    <geom name="obstacle256" type="box" pos="4 17 0.75" size="0.5 0.5 0.75" material="obstacle"/>
    <geom name="obstacle257" type="box" pos="31 25 5.5" size="1.5 1.5 1" material="obstacle"/>
    <geom name="obstacle258" type="box" pos="46 37 3.25" size="1.5 1.5 3.25" material="obstacle"/>
    <geom name="obstacle259" type="box" pos="10 16 2.75" size="0.5 0.5 2.75" material="obstacle"/>
    <geom name="obstacle260" type="box" pos="21.5 2 2.25" size="1 0.5 2.25" material="obstacle"/>
    <geom name="obstacle261" type="box" pos="38 42 0.75" size="1.5 0.5 0.75" material="obstacle"/>
    <geom name="obstacle262" type="box" pos="16.5 42 1.75" size="1 0.5 1.75" material="obstacle"/>
    <geom name="obstacle263" type="box" pos="2.5 36.5 0.75" size="1 1 0.75" material="obstacle"/>
    <geom name="obstacle264" type="box" pos="31.5 36.5 2.75" size="1 1 2.75" material="obstacle"/>
    <geom name="obstacle265" type="box" pos="13.5 43 3" size="1 1.5 1.5" material="obstacle"/>
    <geom name="obstacle266" type="box" pos="41 18.5 2.25" size="1.5 1 2.25" material="obstacle"/>
    <geom name="obstacle267" type="box" pos="5 26.5 0.75" size="0.5 1 0.75" material="obstacle"/>
    <geom name="obstacle268" type="box" pos="3 14 1.25" size="0.5 0.5 1.25" material="obstacle"/>
    <geom name="obstacle269" type="box" pos="34 26 0.75" size="1.5 1.5 0.75" material="obstacle"/>
    <geom name="obstacle270" type="box" pos="45.5 30.5 6" size="1 1 0.5" material="obstacle"/>
    <geom name="obstacle271" type="box" pos="1 41 0.75" size="0.5 1.5 0.75" material="obstacle"/>
    <geom name="obstacle272" type="box" pos="39 17.5 6" size="0.5 1 0.5" material="obstacle"/>
    <geom name="obstacle273" type="box" pos="48.5 4 2.75" size="1 0.5 2.75" material="obstacle"/>
    <geom name="obstacle274" type="box" pos="27 37 5" size="1.5 1.5 0.5" material="obstacle"/>
    <geom name="obstacle275" type="box" pos="27 14.5 3.5" size="1.5 1 1" material="obstacle"/>
    <geom name="obstacle276" type="box" pos="1 30 1.25" size="1.5 0.5 1.25" material="obstacle"/>
    <geom name="obstacle277" type="box" pos="6 29 0.75" size="1.5 1.5 0.75" material="obstacle"/>
    <geom name="obstacle278" type="box" pos="46.5 28 1.25" size="1 0.5 1.25" material="obstacle"/>
    <geom name="obstacle279" type="box" pos="31 47 0.75" size="1.5 0.5 0.75" material="obstacle"/>
    <geom name="obstacle280" type="box" pos="9 26.5 2.25" size="0.5 1 2.25" material="obstacle"/>
    <geom name="obstacle281" type="box" pos="21 25.5 2.75" size="1.5 1 2.75" material="obstacle"/>
    <geom name="obstacle282" type="box" pos="30 30 1.75" size="0.5 1.5 1.75" material="obstacle"/>
    <geom name="obstacle283" type="box" pos="34 44 3" size="1.5 1.5 0.5" material="obstacle"/>
    <geom name="obstacle284" type="box" pos="25 21 5" size="1.5 1.5 1.5" material="obstacle"/>
    <geom name="obstacle285" type="box" pos="21 28 1.25" size="0.5 0.5 1.25" material="obstacle"/>
    <geom name="obstacle286" type="box" pos="18 21 2.75" size="1.5 1.5 2.75" material="obstacle"/>
    <geom name="obstacle287" type="box" pos="38 15 0.75" size="0.5 0.5 0.75" material="obstacle"/>
    <geom name="obstacle288" type="box" pos="44 34 0.75" size="0.5 1.5 0.75" material="obstacle"/>
    <geom name="obstacle289" type="box" pos="10 47 0.75" size="0.5 0.5 0.75" material="obstacle"/>
    <geom name="obstacle290" type="box" pos="8 26 0.75" size="0.5 1.5 0.75" material="obstacle"/>
    <geom name="obstacle291" type="box" pos="31.5 23 6" size="1 0.5 0.5" material="obstacle"/>
    <geom name="obstacle292" type="box" pos="21 11 4" size="0.5 0.5 1.5" material="obstacle"/>
    <geom name="obstacle293" type="box" pos="48 19 2.25" size="1.5 0.5 2.25" material="obstacle"/>
    <geom name="obstacle294" type="box" pos="10.5 29 2.75" size="1 0.5 2.75" material="obstacle"/>
    <geom name="obstacle295" type="box" pos="12 42 4" size="1.5 0.5 1.5" material="obstacle"/>
    <geom name="obstacle296" type="box" pos="3.5 3.5 2.75" size="1 1 2.75" material="obstacle"/>
    <geom name="obstacle297" type="box" pos="22 11 1.75" size="1.5 1.5 1.75" material="obstacle"/>
    <geom name="obstacle298" type="box" pos="12 46.5 1.75" size="0.5 1 1.75" material="obstacle"/>
    <geom name="obstacle299" type="box" pos="31 46 1.25" size="1.5 0.5 1.25" material="obstacle"/>
    <geom name="obstacle300" type="box" pos="1 4.5 2.5" size="0.5 1 1" material="obstacle"/>
    <geom name="obstacle301" type="box" pos="37 1 3.5" size="0.5 0.5 1" material="obstacle"/>
    <geom name="obstacle302" type="box" pos="30 46 1.75" size="1.5 1.5 1.75" material="obstacle"/>
    <geom name="obstacle303" type="box" pos="47 12.5 2.25" size="1.5 1 2.25" material="obstacle"/>
    <geom name="obstacle304" type="box" pos="17 6.5 2.25" size="0.5 1 2.25" material="obstacle"/>
    <geom name="obstacle305" type="box" pos="8 23.5 2.25" size="1.5 1 2.25" material="obstacle"/>
    <geom name="obstacle306" type="box" pos="40 34 1.25" size="0.5 1.5 1.25" material="obstacle"/>
    <geom name="obstacle307" type="box" pos="32 37 0.75" size="0.5 0.5 0.75" material="obstacle"/>
    <geom name="obstacle308" type="box" pos="44 49.5 1.75" size="1.5 1 1.75" material="obstacle"/>
    <geom name="obstacle309" type="box" pos="6 38 3.25" size="1.5 0.5 3.25" material="obstacle"/>
    <geom name="obstacle310" type="box" pos="41 27 2.25" size="1.5 0.5 2.25" material="obstacle"/>
    <geom name="obstacle311" type="box" pos="15 6 5.5" size="1.5 0.5 1" material="obstacle"/>
    <geom name="obstacle312" type="box" pos="35.5 37 2.75" size="1 0.5 2.75" material="obstacle"/>
    <geom name="obstacle313" type="box" pos="11 38 2.25" size="1.5 0.5 2.25" material="obstacle"/>
    <geom name="obstacle314" type="box" pos="1.5 45 1.75" size="1 0.5 1.75" material="obstacle"/>
    <geom name="obstacle315" type="box" pos="19 22.5 2.75" size="1.5 1 2.75" material="obstacle"/>
    <geom name="obstacle316" type="box" pos="37 32.5 4.5" size="1.5 1 1" material="obstacle"/>
    <geom name="obstacle317" type="box" pos="42 8 3.25" size="1.5 0.5 3.25" material="obstacle"/>
    <geom name="obstacle318" type="box" pos="19 9.5 2.75" size="0.5 1 2.75" material="obstacle"/>
    <geom name="obstacle319" type="box" pos="45 8 5.5" size="0.5 0.5 1" material="obstacle"/>
    <geom name="obstacle320" type="box" pos="40 13 4" size="0.5 0.5 1.5" material="obstacle"/>
    <geom name="obstacle321" type="box" pos="1 10 5" size="1.5 0.5 0.5" material="obstacle"/>
    <geom name="obstacle322" type="box" pos="15 22 0.75" size="0.5 1.5 0.75" material="obstacle"/>
    <geom name="obstacle323" type="box" pos="40.5 43.5 1.25" size="1 1 1.25" material="obstacle"/>
    <geom name="obstacle324" type="box" pos="6.5 46 3.25" size="1 0.5 3.25" material="obstacle"/>
    <geom name="obstacle325" type="box" pos="28.5 15.5 3" size="1 1 0.5" material="obstacle"/>
    <geom name="obstacle326" type="box" pos="43 23 2" size="1.5 0.5 0.5" material="obstacle"/>
    <geom name="obstacle327" type="box" pos="21.5 8 2.25" size="1 0.5 2.25" material="obstacle"/>
    <geom name="obstacle328" type="box" pos="49 36 0.75" size="1.5 1.5 0.75" material="obstacle"/>
    <geom name="obstacle329" type="box" pos="14.5 4 0.75" size="1 1.5 0.75" material="obstacle"/>
    <geom name="obstacle330" type="box" pos="16 8 3.5" size="1.5 0.5 1" material="obstacle"/>
    <geom name="obstacle331" type="box" pos="27 41 1.75" size="0.5 0.5 1.75" material="obstacle"/>
    <geom name="obstacle332" type="box" pos="6 31.5 4" size="0.5 1 0.5" material="obstacle"/>
    <geom name="obstacle333" type="box" pos="46.5 45 5" size="1 1.5 0.5" material="obstacle"/>
    <geom name="obstacle334" type="box" pos="3.5 10.5 3.25" size="1 1 3.25" material="obstacle"/>
    <geom name="obstacle335" type="box" pos="17 24 1.25" size="1.5 1.5 1.25" material="obstacle"/>
    <geom name="obstacle336" type="box" pos="19 13 4" size="1.5 0.5 1.5" material="obstacle"/>
    <geom name="obstacle337" type="box" pos="4 24 1.75" size="0.5 0.5 1.75" material="obstacle"/>
    <geom name="obstacle338" type="box" pos="4 49 2.75" size="0.5 1.5 2.75" material="obstacle"/>
    <geom name="obstacle339" type="box" pos="15 27 2.75" size="0.5 0.5 2.75" material="obstacle"/>
    <geom name="obstacle340" type="box" pos="26.5 6 2.75" size="1 0.5 2.75" material="obstacle"/>
    <geom name="obstacle341" type="box" pos="25.5 43 1.75" size="1 1.5 1.75" material="obstacle"/>
    <geom name="obstacle342" type="box" pos="2 41.5 2.25" size="1.5 1 2.25" material="obstacle"/>
    <geom name="obstacle343" type="box" pos="5 10 2" size="1.5 1.5 0.5" material="obstacle"/>
    <geom name="obstacle344" type="box" pos="34 28.5 1.25" size="1.5 1 1.25" material="obstacle"/>
    <geom name="obstacle345" type="box" pos="8.5 39 4.5" size="1 0.5 1" material="obstacle"/>
    <geom name="obstacle346" type="box" pos="3 18.5 2.75" size="0.5 1 2.75" material="obstacle"/>
    <geom name="obstacle347" type="box" pos="8.5 10 3.5" size="1 1.5 1" material="obstacle"/>
    <geom name="obstacle348" type="box" pos="49 41 2.75" size="0.5 1.5 2.75" material="obstacle"/>
    <geom name="obstacle349" type="box" pos="1 17 5" size="1.5 0.5 0.5" material="obstacle"/>
    <geom name="obstacle350" type="box" pos="46 16 5" size="1.5 1.5 0.5" material="obstacle"/>
    <geom name="obstacle351" type="box" pos="26 45 2.75" size="0.5 0.5 2.75" material="obstacle"/>
    <geom name="obstacle352" type="box" pos="37 34 2.75" size="1.5 0.5 2.75" material="obstacle"/>
    <geom name="obstacle353" type="box" pos="5 49 0.75" size="0.5 0.5 0.75" material="obstacle"/>
    <geom name="obstacle354" type="box" pos="11 15.5 2.25" size="0.5 1 2.25" material="obstacle"/>
    <geom name="obstacle355" type="box" pos="2.5 34 1.25" size="1 0.5 1.25" material="obstacle"/>
    <geom name="obstacle356" type="box" pos="45 46.5 1.75" size="1.5 1 1.75" material="obstacle"/>
    <geom name="obstacle357" type="box" pos="10 15 0.75" size="1.5 0.5 0.75" material="obstacle"/>
    <geom name="obstacle358" type="box" pos="42 12 3.5" size="1.5 1.5 1" material="obstacle"/>
    <geom name="obstacle359" type="box" pos="35 39.5 2.25" size="0.5 1 2.25" material="obstacle"/>
    <geom name="obstacle360" type="box" pos="7 48 2.75" size="1.5 1.5 2.75" material="obstacle"/>
    <geom name="obstacle361" type="box" pos="46 20 0.75" size="0.5 1.5 0.75" material="obstacle"/>
    <geom name="obstacle362" type="box" pos="23 44.5 2.25" size="0.5 1 2.25" material="obstacle"/>
    <geom name="obstacle363" type="box" pos="2.5 28 6" size="1 1.5 0.5" material="obstacle"/>
    <geom name="obstacle364" type="box" pos="8 16 4" size="1.5 1.5 0.5" material="obstacle"/>
    <geom name="obstacle365" type="box" pos="31 18 3.25" size="1.5 0.5 3.25" material="obstacle"/>
    <geom name="obstacle366" type="box" pos="17.5 34 4.5" size="1 0.5 1" material="obstacle"/>
    <geom name="obstacle367" type="box" pos="2.5 42 0.75" size="1 1.5 0.75" material="obstacle"/>
    <geom name="obstacle368" type="box" pos="9.5 27 3.25" size="1 1.5 3.25" material="obstacle"/>
    <geom name="obstacle369" type="box" pos="25 48 4" size="1.5 1.5 1.5" material="obstacle"/>
    <geom name="obstacle370" type="box" pos="20 6 4.5" size="0.5 1.5 1" material="obstacle"/>
    <geom name="obstacle371" type="box" pos="12 32 2.75" size="0.5 0.5 2.75" material="obstacle"/>
    <geom name="obstacle372" type="box" pos="6 31.5 1.25" size="1.5 1 1.25" material="obstacle"/>
    <geom name="obstacle373" type="box" pos="40.5 5 1.75" size="1 1.5 1.75" material="obstacle"/>
    <geom name="obstacle374" type="box" pos="36.5 22.5 1.75" size="1 1 1.75" material="obstacle"/>
    <geom name="obstacle375" type="box" pos="15.5 5 2.25" size="1 0.5 2.25" material="obstacle"/>
    <geom name="obstacle376" type="box" pos="22 43 1.25" size="1.5 1.5 1.25" material="obstacle"/>
    <geom name="obstacle377" type="box" pos="17 41 1.25" size="1.5 0.5 1.25" material="obstacle"/>
    <geom name="obstacle378" type="box" pos="15.5 5.5 2.5" size="1 1 1" material="obstacle"/>
    <geom name="obstacle379" type="box" pos="15 15 1.75" size="1.5 1.5 1.75" material="obstacle"/>
    <geom name="obstacle380" type="box" pos="29 18 3" size="0.5 1.5 0.5" material="obstacle"/>
    <geom name="obstacle381" type="box" pos="15 3 3" size="1.5 1.5 0.5" material="obstacle"/>
    <geom name="obstacle382" type="box" pos="28.5 12 5.5" size="1 1.5 1" material="obstacle"/>
    <geom name="obstacle383" type="box" pos="2 16 3.25" size="0.5 0.5 3.25" material="obstacle"/>
    <geom name="obstacle384" type="box" pos="46 14 2.75" size="0.5 0.5 2.75" material="obstacle"/>
    <geom name="obstacle385" type="box" pos="29.5 22 3" size="1 0.5 0.5" material="obstacle"/>
    <geom name="obstacle386" type="box" pos="3 30.5 2.75" size="0.5 1 2.75" material="obstacle"/>
    <geom name="obstacle387" type="box" pos="49.5 32.5 3.25" size="1 1 3.25" material="obstacle"/>
    <geom name="obstacle388" type="box" pos="0 5.5 5.5" size="0.5 1 1" material="obstacle"/>
    <geom name="obstacle389" type="box" pos="8 37 5" size="0.5 0.5 1.5" material="obstacle"/>
    <geom name="obstacle390" type="box" pos="11 4 1.25" size="0.5 0.5 1.25" material="obstacle"/>
    <geom name="obstacle391" type="box" pos="23.5 13.5 3" size="1 1 0.5" material="obstacle"/>
    <geom name="obstacle392" type="box" pos="43.5 15.5 2.25" size="1 1 2.25" material="obstacle"/>
    <geom name="obstacle393" type="box" pos="31 31 0.75" size="0.5 1.5 0.75" material="obstacle"/>
    <geom name="obstacle394" type="box" pos="17 32 4.5" size="1.5 1.5 1" material="obstacle"/>
    <geom name="obstacle395" type="box" pos="48 17 2.5" size="1.5 1.5 1" material="obstacle"/>
    <geom name="obstacle396" type="box" pos="3 6 1.25" size="1.5 1.5 1.25" material="obstacle"/>
    <geom name="obstacle397" type="box" pos="8 18 2" size="1.5 0.5 0.5" material="obstacle"/>
    <geom name="obstacle398" type="box" pos="45 42.5 2.75" size="0.5 1 2.75" material="obstacle"/>
    <geom name="obstacle399" type="box" pos="9 20.5 5.5" size="1.5 1 1" material="obstacle"/>
    <site name="landmark0" type="box" pos="47.5 11.5 3.5" size="1 1 1" rgba="0.85 0.2 0.85 0.55"/>
    <site name="landmark1" type="box" pos="47.5 42.5 1.5" size="1 1 1" rgba="0.85 0.2 0.85 0.55"/>
    <site name="landmark2" type="box" pos="43.5 27.5 4.5" size="1 1 1" rgba="0.85 0.2 0.85 0.55"/>
    <site name="landmark3" type="box" pos="18.5 1.5 3.5" size="1 1 1" rgba="0.85 0.2 0.85 0.55"/>
    <site name="landmark4" type="box" pos="1.5 14.5 5.5" size="1 1 1" rgba="0.85 0.2 0.85 0.55"/>
    <site name="landmark5" type="box" pos="44.5 29.5 5.5" size="1 1 1" rgba="0.85 0.2 0.85 0.55"/>
    <site name="landmark6" type="box" pos="33.5 47.5 1.5" size="1 1 1" rgba="0.85 0.2 0.85 0.55"/>
    <site name="landmark7" type="box" pos="22.5 21.5 2.5" size="1 1 1" rgba="0.85 0.2 0.85 0.55"/>
    <site name="landmark8" type="box" pos="21.5 38.5 3.5" size="1 1 1" rgba="0.85 0.2 0.85 0.55"/>
    <site name="landmark9" type="box" pos="1.5 21.5 3.5" size="1 1 1" rgba="0.85 0.2 0.85 0.55"/>
    <site name="landmark10" type="box" pos="12.5 1.5 4.5" size="1 1 1" rgba="0.85 0.2 0.85 0.55"/>
    <site name="landmark11" type="box" pos="14.5 21.5 4.5" size="1 1 1" rgba="0.85 0.2 0.85 0.55"/>
    <site name="landmark12" type="box" pos="1.5 29.5 5.5" size="1 1 1" rgba="0.85 0.2 0.85 0.55"/>
    <site name="landmark13" type="box" pos="14.5 19.5 2.5" size="1 1 1" rgba="0.85 0.2 0.85 0.55"/>
    <site name="landmark14" type="box" pos="8.5 31.5 5.5" size="1 1 1" rgba="0.85 0.2 0.85 0.55"/>
    <site name="landmark15" type="box" pos="18.5 3.5 4.5" size="1 1 1" rgba="0.85 0.2 0.85 0.55"/>
    <site name="landmark16" type="box" pos="14.5 7.5 1.5" size="1 1 1" rgba="0.85 0.2 0.85 0.55"/>
    <site name="landmark17" type="box" pos="1.5 2.5 2.5" size="1 1 1" rgba="0.85 0.2 0.85 0.55"/>
    <site name="landmark18" type="box" pos="31.5 20.5 3.5" size="1 1 1" rgba="0.85 0.2 0.85 0.55"/>
    <site name="landmark19" type="box" pos="16.5 33.5 3.5" size="1 1 1" rgba="0.85 0.2 0.85 0.55"/>
    <site name="landmark20" type="box" pos="32.5 9.5 4.5" size="1 1 1" rgba="0.85 0.2 0.85 0.55"/>
    <site name="landmark21" type="box" pos="24.5 32.5 1.5" size="1 1 1" rgba="0.85 0.2 0.85 0.55"/>
    <site name="landmark22" type="box" pos="16.5 5.5 1.5" size="1 1 1" rgba="0.85 0.2 0.85 0.55"/>
    <site name="landmark23" type="box" pos="48.5 19.5 3.5" size="1 1 1" rgba="0.85 0.2 0.85 0.55"/>
    <site name="danger0" type="box" pos="41.5 2 5.5" size="1 0.5 1" rgba="0.9 0.22 0.22 0.55"/>
    <site name="danger1" type="box" pos="1.5 7.5 1.5" size="1 1 1" rgba="0.9 0.22 0.22 0.55"/>
    <site name="danger2" type="box" pos="13.5 13 2.5" size="1 0.5 1" rgba="0.9 0.22 0.22 0.55"/>
    <site name="danger3" type="box" pos="35 41.5 4" size="0.5 1 0.5" rgba="0.9 0.22 0.22 0.55"/>
    <site name="danger4" type="box" pos="10 33.5 3.5" size="0.5 1 1" rgba="0.9 0.22 0.22 0.55"/>
    <site name="spawn0" type="sphere" pos="25 25 3" size="0.35" rgba="1 0.6 0.2 0.6"/>
    <site name="goal0" type="sphere" pos="49 39 6" size="0.5" rgba="0.15 0.85 0.2 0.75"/>
  </worldbody>
  <keyframe>
    <key name="home" qpos="25 25 3" ctrl="25 25 3"/>
  </keyframe>
</mujoco>
