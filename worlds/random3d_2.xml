<!-- Random3D "random3d_2" (SCENARIOS.md), written by `ropras3 world gen random3d --obstacles 200
     --dangers 10 --landmarks 24 --seed 2 --min-goal-moves 40`: do not edit by hand. The
     lattice is the integer points of [0, 50]^2 x [0, 6] (spawn at the centre, 25 25 3); obstacles fill
     whole unit cells around lattice points, so a lattice point is either inside an obstacle or 0.25 m
     clear of every face with the 0.25 m robot box; `bounds`, the box the robot's body stays in,
     is that lattice grown by 0.5 m (the walls' inner faces). The goal's shortest danger-free path from the spawn
     is 43 moves. -->
<mujoco model="random3d_2">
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
    <numeric name="goal_path_moves" data="43"/>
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
    <geom name="obstacle0" type="box" pos="12 34 2.75" size="1.5 0.5 2.75" material="obstacle"/>
    <geom name="obstacle1" type="box" pos="34 17.5 5" size="1.5 1 0.5" material="obstacle"/>
    <geom name="obstacle2" type="box" pos="20 20 4" size="1.5 0.5 1.5" material="obstacle"/>
    <geom name="obstacle3" type="box" pos="26.5 31 1.75" size="1 0.5 1.75" material="obstacle"/>
    <geom name="obstacle4" type="box" pos="17 21.5 1.25" size="1.5 1 1.25" material="obstacle"/>
    <geom name="obstacle5" type="box" pos="18.5 32 0.75" size="1 0.5 0.75" material="obstacle"/>
    <geom name="obstacle6" type="box" pos="41 32.5 2.75" size="0.5 1 2.75" material="obstacle"/>
    <geom name="obstacle7" type="box" pos="31 5.5 5.5" size="0.5 1 1" material="obstacle"/>
    <geom name="obstacle8" type="box" pos="33 20 1.75" size="0.5 0.5 1.75" material="obstacle"/>
    <geom name="obstacle9" type="box" pos="36 19 4" size="1.5 0.5 0.5" material="obstacle"/>
    <geom name="obstacle10" type="box" pos="23 3 2.75" size="1.5 0.5 2.75" material="obstacle"/>
    <geom name="obstacle11" type="box" pos="25.5 22.5 1.75" size="1 1 1.75" material="obstacle"/>
    <geom name="obstacle12" type="box" pos="19 3 2.75" size="1.5 0.5 2.75" material="obstacle"/>
    <geom name="obstacle13" type="box" pos="38 8.5 4.5" size="1.5 1 1" material="obstacle"/>
    <geom name="obstacle14" type="box" pos="49 39 0.75" size="1.5 1.5 0.75" material="obstacle"/>
    <geom name="obstacle15" type="box" pos="28 45.5 5" size="1.5 1 1.5" material="obstacle"/>
    <geom name="obstacle16" type="box" pos="6.5 13 0.75" size="1 1.5 0.75" material="obstacle"/>
    <geom name="obstacle17" type="box" pos="15 9.5 3.25" size="0.5 1 3.25" material="obstacle"/>
    <geom name="obstacle18" type="box" pos="28.5 45.5 1.75" size="1 1 1.75" material="obstacle"/>
    <geom name="obstacle19" type="box" pos="23 31.5 1.25" size="1.5 1 1.25" material="obstacle"/>
    <geom name="obstacle20" type="box" pos="11 3.5 3.25" size="1.5 1 3.25" material="obstacle"/>
    <geom name="obstacle21" type="box" pos="26.5 14 6" size="1 1.5 0.5" material="obstacle"/>
    <geom name="obstacle22" type="box" pos="36.5 37 3.25" size="1 1.5 3.25" material="obstacle"/>
    <geom name="obstacle23" type="box" pos="41 2 5" size="1.5 0.5 0.5" material="obstacle"/>
    <geom name="obstacle24" type="box" pos="44 37 5.5" size="1.5 0.5 1" material="obstacle"/>
    <geom name="obstacle25" type="box" pos="26 9 1.25" size="0.5 0.5 1.25" material="obstacle"/>
    <geom name="obstacle26" type="box" pos="20 23.5 1.75" size="0.5 1 1.75" material="obstacle"/>
    <geom name="obstacle27" type="box" pos="24 47 5" size="0.5 1.5 0.5" material="obstacle"/>
    <geom name="obstacle28" type="box" pos="9 47 1.25" size="0.5 1.5 1.25" material="obstacle"/>
    <geom name="obstacle29" type="box" pos="17 15.5 3" size="0.5 1 1.5" material="obstacle"/>
    <geom name="obstacle30" type="box" pos="11.5 34 4" size="1 0.5 1.5" material="obstacle"/>
    <geom name="obstacle31" type="box" pos="12 20 4" size="0.5 1.5 0.5" material="obstacle"/>
    <geom name="obstacle32" type="box" pos="14 26 0.75" size="0.5 0.5 0.75" material="obstacle"/>
    <geom name="obstacle33" type="box" pos="16.5 23 0.75" size="1 0.5 0.75" material="obstacle"/>
    <geom name="obstacle34" type="box" pos="39 39.5 1.25" size="0.5 1 1.25" material="obstacle"/>
    <geom name="obstacle35" type="box" pos="4.5 49 2.25" size="1 1.5 2.25" material="obstacle"/>
    <geom name="obstacle36" type="box" pos="26 5.5 3.25" size="0.5 1 3.25" material="obstacle"/>
    <geom name="obstacle37" type="box" pos="34 39.5 0.75" size="0.5 1 0.75" material="obstacle"/>
    <geom name="obstacle38" type="box" pos="7 17 2.75" size="0.5 0.5 2.75" material="obstacle"/>
    <geom name="obstacle39" type="box" pos="43 47.5 1.75" size="0.5 1 1.75" material="obstacle"/>
    <geom name="obstacle40" type="box" pos="14 30 2.75" size="1.5 1.5 2.75" material="obstacle"/>
    <geom name="obstacle41" type="box" pos="15 21 1.25" size="0.5 0.5 1.25" material="obstacle"/>
    <geom name="obstacle42" type="box" pos="6 11 1.25" size="0.5 1.5 1.25" material="obstacle"/>
    <geom name="obstacle43" type="box" pos="13 27 1.75" size="0.5 1.5 1.75" material="obstacle"/>
    <geom name="obstacle44" type="box" pos="17 26 4" size="0.5 1.5 1.5" material="obstacle"/>
    <geom name="obstacle45" type="box" pos="36.5 12.5 1.75" size="1 1 1.75" material="obstacle"/>
    <geom name="obstacle46" type="box" pos="18.5 32 5.5" size="1 0.5 1" material="obstacle"/>
    <geom name="obstacle47" type="box" pos="37 8 2.25" size="1.5 1.5 2.25" material="obstacle"/>
    <geom name="obstacle48" type="box" pos="45 36 3.25" size="0.5 1.5 3.25" material="obstacle"/>
    <geom name="obstacle49" type="box" pos="10 30 3" size="0.5 1.5 1.5" material="obstacle"/>
    <geom name="obstacle50" type="box" pos="18 43.5 4.5" size="0.5 1 1" material="obstacle"/>
    <geom name="obstacle51" type="box" pos="22 35 3.25" size="0.5 1.5 3.25" material="obstacle"/>
    <geom name="obstacle52" type="box" pos="3.5 10.5 4.5" size="1 1 1" material="obstacle"/>
    <geom name="obstacle53" type="box" pos="9 35 1.75" size="1.5 0.5 1.75" material="obstacle"/>
    <geom name="obstacle54" type="box" pos="9 14.5 2" size="1.5 1 0.5" material="obstacle"/>
    <geom name="obstacle55" type="box" pos="38 26 3.25" size="0.5 1.5 3.25" material="obstacle"/>
    <geom name="obstacle56" type="box" pos="28.5 25.5 4" size="1 1 0.5" material="obstacle"/>
    <geom name="obstacle57" type="box" pos="2.5 10.5 5" size="1 1 0.5" material="obstacle"/>
    <geom name="obstacle58" type="box" pos="8.5 29.5 3.25" size="1 1 3.25" material="obstacle"/>
    <geom name="obstacle59" type="box" pos="45 4.5 3.25" size="1.5 1 3.25" material="obstacle"/>
    <geom name="obstacle60" type="box" pos="33 22.5 0.75" size="1.5 1 0.75" material="obstacle"/>
    <geom name="obstacle61" type="box" pos="38 26 2.75" size="0.5 0.5 2.75" material="obstacle"/>
    <geom name="obstacle62" type="box" pos="46 2 2.75" size="0.5 1.5 2.75" material="obstacle"/>
    <geom name="obstacle63" type="box" pos="24.5 22.5 2.25" size="1 1 2.25" material="obstacle"/>
    <geom name="obstacle64" type="box" pos="16 25 3" size="1.5 0.5 1.5" material="obstacle"/>
    <geom name="obstacle65" type="box" pos="49 16 5.5" size="1.5 1.5 1" material="obstacle"/>
    <geom name="obstacle66" type="box" pos="10 46 4.5" size="1.5 0.5 1" material="obstacle"/>
    <geom name="obstacle67" type="box" pos="37.5 14.5 2.75" size="1 1 2.75" material="obstacle"/>
    <geom name="obstacle68" type="box" pos="28 38.5 1.75" size="0.5 1 1.75" material="obstacle"/>
    <geom name="obstacle69" type="box" pos="41 27 0.75" size="1.5 0.5 0.75" material="obstacle"/>
    <geom name="obstacle70" type="box" pos="30.5 47 3.25" size="1 0.5 3.25" material="obstacle"/>
    <geom name="obstacle71" type="box" pos="1.5 46 6" size="1 1.5 0.5" material="obstacle"/>
    <geom name="obstacle72" type="box" pos="44 31 0.75" size="0.5 1.5 0.75" material="obstacle"/>
    <geom name="obstacle73" type="box" pos="37 43 2.5" size="1.5 1.5 1" material="obstacle"/>
    <geom name="obstacle74" type="box" pos="12.5 39 4" size="1 0.5 1.5" material="obstacle"/>
    <geom name="obstacle75" type="box" pos="8 20.5 3" size="1.5 1 0.5" material="obstacle"/>
    <geom name="obstacle76" type="box" pos="41 10 1.25" size="0.5 1.5 1.25" material="obstacle"/>
    <geom name="obstacle77" type="box" pos="28 16.5 3" size="0.5 1 1.5" material="obstacle"/>
    <geom name="obstacle78" type="box" pos="15 12 1.25" size="1.5 1.5 1.25" material="obstacle"/>
    <geom name="obstacle79" type="box" pos="8.5 21.5 1.25" size="1 1 1.25" material="obstacle"/>
    <geom name="obstacle80" type="box" pos="7 15 2.75" size="1.5 1.5 2.75" material="obstacle"/>
    <geom name="obstacle81" type="box" pos="42.5 18 0.75" size="1 0.5 0.75" material="obstacle"/>
    <geom name="obstacle82" type="box" pos="22 34 4.5" size="1.5 0.5 1" material="obstacle"/>
    <geom name="obstacle83" type="box" pos="24 30.5 2.25" size="1.5 1 2.25" material="obstacle"/>
    <geom name="obstacle84" type="box" pos="32 1 1.75" size="0.5 0.5 1.75" material="obstacle"/>
    <geom name="obstacle85" type="box" pos="8.5 23.5 3.5" size="1 1 1" material="obstacle"/>
    <geom name="obstacle86" type="box" pos="30 7 2.25" size="0.5 1.5 2.25" material="obstacle"/>
    <geom name="obstacle87" type="box" pos="39 43 5" size="0.5 0.5 1.5" material="obstacle"/>
    <geom name="obstacle88" type="box" pos="27 25 5" size="0.5 1.5 1.5" material="obstacle"/>
    <geom name="obstacle89" type="box" pos="25 30 1.75" size="0.5 1.5 1.75" material="obstacle"/>
    <geom name="obstacle90" type="box" pos="40 22 0.75" size="0.5 1.5 0.75" material="obstacle"/>
    <geom name="obstacle91" type="box" pos="7.5 28.5 6" size="1 1 0.5" material="obstacle"/>
    <geom name="obstacle92" type="box" pos="33.5 30.5 0.75" size="1 1 0.75" material="obstacle"/>
    <geom name="obstacle93" type="box" pos="22 1 3" size="0.5 0.5 1.5" material="obstacle"/>
    <geom name="obstacle94" type="box" pos="19.5 45 2.75" size="1 0.5 2.75" material="obstacle"/>
    <geom name="obstacle95" type="box" pos="45.5 23 2.75" size="1 0.5 2.75" material="obstacle"/>
    <geom name="obstacle96" type="box" pos="29 5.5 4" size="0.5 1 1.5" material="obstacle"/>
    <geom name="obstacle97" type="box" pos="45 41 5" size="1.5 1.5 1.5" material="obstacle"/>
    <geom name="obstacle98" type="box" pos="8 6 1.25" size="1.5 1.5 1.25" material="obstacle"/>
    <geom name="obstacle99" type="box" pos="11 22 3" size="1.5 1.5 1.5" material="obstacle"/>
    <geom name="obstacle100" type="box" pos="32 1 5" size="1.5 0.5 0.5" material="obstacle"/>
    <geom name="obstacle101" type="box" pos="39 20 3.25" size="1.5 1.5 3.25" material="obstacle"/>
    <geom name="obstacle102" type="box" pos="2 21 6" size="0.5 0.5 0.5" material="obstacle"/>
    <geom name="obstacle103" type="box" pos="34.5 19.5 1.75" size="1 1 1.75" material="obstacle"/>
    <geom name="obstacle104" type="box" pos="2 41 3.25" size="0.5 1.5 3.25" material="obstacle"/>
    <geom name="obstacle105" type="box" pos="4 17 1.25" size="0.5 0.5 1.25" material="obstacle"/>
    <geom name="obstacle106" type="box" pos="25.5 42.5 1.25" size="1 1 1.25" material="obstacle"/>
    <geom name="obstacle107" type="box" pos="20 31 2" size="1.5 1.5 0.5" material="obstacle"/>
    <geom name="obstacle108" type="box" pos="34 10.5 2.75" size="0.5 1 2.75" material="obstacle"/>
    <geom name="obstacle109" type="box" pos="37 8 1.25" size="1.5 1.5 1.25" material="obstacle"/>
    <geom name="obstacle110" type="box" pos="5 34 1.75" size="0.5 1.5 1.75" material="obstacle"/>
    <geom name="obstacle111" type="box" pos="35.5 37.5 5.5" size="1 1 1" material="obstacle"/>
    <geom name="obstacle112" type="box" pos="7 30 4" size="1.5 1.5 1.5" material="obstacle"/>
    <geom name="obstacle113" type="box" pos="3 3 3" size="0.5 0.5 1.5" material="obstacle"/>
    <geom name="obstacle114" type="box" pos="11 47 3" size="1.5 0.5 1.5" material="obstacle"/>
    <geom name="obstacle115" type="box" pos="47.5 49.5 2.75" size="1 1 2.75" material="obstacle"/>
    <geom name="obstacle116" type="box" pos="41 27.5 1.75" size="1.5 1 1.75" material="obstacle"/>
    <geom name="obstacle117" type="box" pos="24 42.5 2.25" size="0.5 1 2.25" material="obstacle"/>
    <geom name="obstacle118" type="box" pos="35.5 42 2.25" size="1 1.5 2.25" material="obstacle"/>
    <geom name="obstacle119" type="box" pos="9 11 1.75" size="1.5 1.5 1.75" material="obstacle"/>
    <geom name="obstacle120" type="box" pos="42 42.5 5" size="1.5 1 1.5" material="obstacle"/>
    <geom name="obstacle121" type="box" pos="33.5 48 1.75" size="1 0.5 1.75" material="obstacle"/>
    <geom name="obstacle122" type="box" pos="31 6 2.75" size="1.5 1.5 2.75" material="obstacle"/>
    <geom name="obstacle123" type="box" pos="24 45 5.5" size="1.5 1.5 1" material="obstacle"/>
    <geom name="obstacle124" type="box" pos="10 32.5 1.75" size="1.5 1 1.75" material="obstacle"/>
    <geom name="obstacle125" type="box" pos="36.5 8 0.75" size="1 1.5 0.75" material="obstacle"/>
    <geom name="obstacle126" type="box" pos="40 48 2.75" size="0.5 0.5 2.75" material="obstacle"/>
    <geom name="obstacle127" type="box" pos="36 28.5 0.75" size="1.5 1 0.75" material="obstacle"/>
    <geom name="obstacle128" type="box" pos="12 8 2.25" size="1.5 1.5 2.25" material="obstacle"/>
    <geom name="obstacle129" type="box" pos="8.5 15.5 4" size="1 1 1.5" material="obstacle"/>
    <geom name="obstacle130" type="box" pos="29.5 16 3.25" size="1 0.5 3.25" material="obstacle"/>
    <geom name="obstacle131" type="box" pos="46 33.5 2" size="0.5 1 0.5" material="obstacle"/>
    <geom name="obstacle132" type="box" pos="22 50 3.5" size="0.5 0.5 1" material="obstacle"/>
    <geom name="obstacle133" type="box" pos="34.5 32 2.75" size="1 1.5 2.75" material="obstacle"/>
    <geom name="obstacle134" type="box" pos="14 26 1.75" size="1.5 1.5 1.75" material="obstacle"/>
    <geom name="obstacle135" type="box" pos="13 26.5 5" size="1.5 1 0.5" material="obstacle"/>
    <geom name="obstacle136" type="box" pos="10 18.5 1.75" size="1.5 1 1.75" material="obstacle"/>
    <geom name="obstacle137" type="box" pos="25.5 8.5 0.75" size="1 1 0.75" material="obstacle"/>
    <geom name="obstacle138" type="box" pos="46 0 0.75" size="0.5 0.5 0.75" material="obstacle"/>
    <geom name="obstacle139" type="box" pos="43.5 45 2.75" size="1 1.5 2.75" material="obstacle"/>
    <geom name="obstacle140" type="box" pos="14.5 17 4" size="1 1.5 1.5" material="obstacle"/>
    <geom name="obstacle141" type="box" pos="43.5 21.5 2.75" size="1 1 2.75" material="obstacle"/>
    <geom name="obstacle142" type="box" pos="15 25.5 3.5" size="1.5 1 1" material="obstacle"/>
    <geom name="obstacle143" type="box" pos="3 30 2.75" size="1.5 1.5 2.75" material="obstacle"/>
    <geom name="obstacle144" type="box" pos="35 23.5 5" size="1.5 1 1.5" material="obstacle"/>
    <geom name="obstacle145" type="box" pos="31.5 15 2.25" size="1 0.5 2.25" material="obstacle"/>
    <geom name="obstacle146" type="box" pos="6 32 5.5" size="0.5 1.5 1" material="obstacle"/>
    <geom name="obstacle147" type="box" pos="5 17 2.75" size="1.5 0.5 2.75" material="obstacle"/>
    <geom name="obstacle148" type="box" pos="43 43 2.25" size="0.5 0.5 2.25" material="obstacle"/>
    <geom name="obstacle149" type="box" pos="48 28.5 3" size="1.5 1 0.5" material="obstacle"/>
    <geom name="obstacle150" type="box" pos="9.5 31.5 1.25" size="1 1 1.25" material="obstacle"/>
    <geom name="obstacle151" type="box" pos="48 25 3.25" size="1.5 1.5 3.25" material="obstacle"/>
    <geom name="obstacle152" type="box" pos="11.5 13 2.75" size="1 1.5 2.75" material="obstacle"/>
    <geom name="obstacle153" type="box" pos="41 41 2.5" size="1.5 0.5 1" material="obstacle"/>
    <geom name="obstacle154" type="box" pos="31 50 2.25" size="1.5 0.5 2.25" material="obstacle"/>
    <geom name="obstacle155" type="box" pos="33 27 2.75" size="1.5 0.5 2.75" material="obstacle"/>
    <geom name="obstacle156" type="box" pos="8 6.5 1.75" size="1.5 1 1.75" material="obstacle"/>
    <geom name="obstacle157" type="box" pos="2 21 3" size="0.5 1.5 0.5" material="obstacle"/>
    <geom name="obstacle158" type="box" pos="24 45.5 2.25" size="0.5 1 2.25" material="obstacle"/>
    <geom name="obstacle159" type="box" pos="26 42.5 3.5" size="1.5 1 1" material="obstacle"/>
    <geom name="obstacle160" type="box" pos="25.5 14.5 1.25" size="1 1 1.25" material="obstacle"/>
    <geom name="obstacle161" type="box" pos="29 15 1.25" size="1.5 1.5 1.25" material="obstacle"/>
    <geom name="obstacle162" type="box" pos="38 2 1.75" size="0.5 1.5 1.75" material="obstacle"/>
    <geom name="obstacle163" type="box" pos="45 23 2.25" size="0.5 0.5 2.25" material="obstacle"/>
    <geom name="obstacle164" type="box" pos="4 33 1.25" size="1.5 0.5 1.25" material="obstacle"/>
    <geom name="obstacle165" type="box" pos="11 0 2.75" size="1.5 0.5 2.75" material="obstacle"/>
    <geom name="obstacle166" type="box" pos="18.5 8 3.25" size="1 0.5 3.25" material="obstacle"/>
    <geom name="obstacle167" type="box" pos="33 34 2.5" size="1.5 0.5 1" material="obstacle"/>
    <geom name="obstacle168" type="box" pos="33 30 1.25" size="1.5 0.5 1.25" material="obstacle"/>
    <geom name="obstacle169" type="box" pos="27.5 11 3" size="1 1.5 1.5" material="obstacle"/>
    <geom name="obstacle170" type="box" pos="37 41.5 3.25" size="0.5 1 3.25" material="obstacle"/>
    <geom name="obstacle171" type="box" pos="49 29.5 0.75" size="0.5 1 0.75" material="obstacle"/>
    <geom name="obstacle172" type="box" pos="38.5 17.5 1.25" size="1 1 1.25" material="obstacle"/>
    <geom name="obstacle173" type="box" pos="39 6 1.75" size="1.5 1.5 1.75" material="obstacle"/>
    <geom name="obstacle174" type="box" pos="39 34.5 2.25" size="0.5 1 2.25" material="obstacle"/>
    <geom name="obstacle175" type="box" pos="19 8 4.5" size="1.5 1.5 1" material="obstacle"/>
    <geom name="obstacle176" type="box" pos="43 48 2.75" size="0.5 1.5 2.75" material="obstacle"/>
    <geom name="obstacle177" type="box" pos="23 28 4" size="1.5 1.5 1.5" material="obstacle"/>
    <geom name="obstacle178" type="box" pos="10 41 1.75" size="1.5 1.5 1.75" material="obstacle"/>
    <geom name="obstacle179" type="box" pos="32 24 2.75" size="1.5 0.5 2.75" material="obstacle"/>
    <geom name="obstacle180" type="box" pos="44 3.5 5" size="1.5 1 0.5" material="obstacle"/>
    <geom name="obstacle181" type="box" pos="22.5 18.5 1.25" size="1 1 1.25" material="obstacle"/>
    <geom name="obstacle182" type="box" pos="22 48.5 1.75" size="0.5 1 1.75" material="obstacle"/>
    <geom name="obstacle183" type="box" pos="33.5 13.5 0.75" size="1 1 0.75" material="obstacle"/>
    <geom name="obstacle184" type="box" pos="30.5 32.5 1.25" size="1 1 1.25" material="obstacle"/>
    <geom name="obstacle185" type="box" pos="45 25.5 0.75" size="1.5 1 0.75" material="obstacle"/>
    <geom name="obstacle186" type="box" pos="32 13 3.5" size="0.5 1.5 1" material="obstacle"/>
    <geom name="obstacle187" type="box" pos="29 21 5" size="0.5 1.5 0.5" material="obstacle"/>
    <geom name="obstacle188" type="box" pos="42.5 3.5 1.75" size="1 1 1.75" material="obstacle"/>
    <geom name="obstacle189" type="box" pos="9.5 31 3.25" size="1 1.5 3.25" material="obstacle"/>
    <geom name="obstacle190" type="box" pos="12 49 5" size="0.5 0.5 1.5" material="obstacle"/>
    <geom name="obstacle191" type="box" pos="20 41 3" size="0.5 0.5 1.5" material="obstacle"/>
    <geom name="obstacle192" type="box" pos="4 8 0.75" size="0.5 0.5 0.75" material="obstacle"/>
    <geom name="obstacle193" type="box" pos="41 40.5 2.25" size="0.5 1 2.25" material="obstacle"/>
    <geom name="obstacle194" type="box" pos="46.5 33 3.25" size="1 1.5 3.25" material="obstacle"/>
    <geom name="obstacle195" type="box" pos="18 27 3.25" size="1.5 1.5 3.25" material="obstacle"/>
    <geom name="obstacle196" type="box" pos="22.5 5.5 0.75" size="1 1 0.75" material="obstacle"/>
    <geom name="obstacle197" type="box" pos="27 36.5 0.75" size="0.5 1 0.75" material="obstacle"/>
    <geom name="obstacle198" type="box" pos="29.5 16 2.25" size="1 1.5 2.25" material="obstacle"/>
    <geom name="obstacle199" type="box" pos="30 48.5 2.75" size="0.5 1 2.75" material="obstacle"/>
    <site name="landmark0" type="box" pos="32.5 36.5 5.5" size="1 1 1" rgba="0.85 0.2 0.85 0.55"/>
    <site name="landmark1" type="box" pos="36.5 45.5 5.5" size="1 1 1" rgba="0.85 0.2 0.85 0.55"/>
    <site name="landmark2" type="box" pos="34.5 30.5 2.5" size="1 1 1" rgba="0.85 0.2 0.85 0.55"/>
    <site name="landmark3" type="box" pos="39.5 0.5 4.5" size="1 1 1" rgba="0.85 0.2 0.85 0.55"/>
    <site name="landmark4" type="box" pos="41.5 31.5 2.5" size="1 1 1" rgba="0.85 0.2 0.85 0.55"/>
    <site name="landmark5" type="box" pos="11.5 39.5 5.5" size="1 1 1" rgba="0.85 0.2 0.85 0.55"/>
    <site name="landmark6" type="box" pos="29.5 11.5 5.5" size="1 1 1" rgba="0.85 0.2 0.85 0.55"/>
    <site name="landmark7" type="box" pos="26.5 21.5 2.5" size="1 1 1" rgba="0.85 0.2 0.85 0.55"/>
    <site name="landmark8" type="box" pos="12.5 20.5 3.5" size="1 1 1" rgba="0.85 0.2 0.85 0.55"/>
    <site name="landmark9" type="box" pos="46.5 1.5 4.5" size="1 1 1" rgba="0.85 0.2 0.85 0.55"/>
    <site name="landmark10" type="box" pos="26.5 42.5 3.5" size="1 1 1" rgba="0.85 0.2 0.85 0.55"/>
    <site name="landmark11" type="box" pos="44.5 2.5 5.5" size="1 1 1" rgba="0.85 0.2 0.85 0.55"/>
    <site name="landmark12" type="box" pos="47.5 20.5 2.5" size="1 1 1" rgba="0.85 0.2 0.85 0.55"/>
    <site name="landmark13" type="box" pos="33.5 21.5 4.5" size="1 1 1" rgba="0.85 0.2 0.85 0.55"/>
    <site name="landmark14" type="box" pos="16.5 46.5 3.5" size="1 1 1" rgba="0.85 0.2 0.85 0.55"/>
    <site name="landmark15" type="box" pos="47.5 19.5 3.5" size="1 1 1" rgba="0.85 0.2 0.85 0.55"/>
    <site name="landmark16" type="box" pos="12.5 9.5 4.5" size="1 1 1" rgba="0.85 0.2 0.85 0.55"/>
    <site name="landmark17" type="box" pos="17.5 45.5 4.5" size="1 1 1" rgba="0.85 0.2 0.85 0.55"/>
    <site name="landmark18" type="box" pos="25.5 23.5 3.5" size="1 1 1" rgba="0.85 0.2 0.85 0.55"/>
    <site name="landmark19" type="box" pos="46.5 20.5 1.5" size="1 1 1" rgba="0.85 0.2 0.85 0.55"/>
    <site name="landmark20" type="box" pos="17.5 31.5 5.5" size="1 1 1" rgba="0.85 0.2 0.85 0.55"/>
    <site name="landmark21" type="box" pos="49.5 9.5 1.5" size="1 1 1" rgba="0.85 0.2 0.85 0.55"/>
    <site name="landmark22" type="box" pos="33.5 23.5 1.5" size="1 1 1" rgba="0.85 0.2 0.85 0.55"/>
    <site name="landmark23" type="box" pos="47.5 25.5 3.5" size="1 1 1" rgba="0.85 0.2 0.85 0.55"/>
    <site name="danger0" type="box" pos="38 7 6" size="0.5 0.5 0.5" rgba="0.9 0.22 0.22 0.55"/>
    <site name="danger1" type="box" pos="8 42 2.5" size="0.5 0.5 1" rgba="0.9 0.22 0.22 0.55"/>
    <site name="danger2" type="box" pos="0.5 15 4.5" size="1 0.5 1" rgba="0.9 0.22 0.22 0.55"/>
    <site name="danger3" type="box" pos="18.5 43.5 3" size="1 1 0.5" rgba="0.9 0.22 0.22 0.55"/>
    <site name="danger4" type="box" pos="6.5 22 5.5" size="1 0.5 1" rgba="0.9 0.22 0.22 0.55"/>
    <site name="danger5" type="box" pos="11.5 45.5 2" size="1 1 0.5" rgba="0.9 0.22 0.22 0.55"/>
    <site name="danger6" type="box" pos="4.5 20 4" size="1 0.5 0.5" rgba="0.9 0.22 0.22 0.55"/>
    <site name="danger7" type="box" pos="2.5 5 2.5" size="1 0.5 1" rgba="0.9 0.22 0.22 0.55"/>
    <site name="danger8" type="box" pos="31.5 42 5" size="1 0.5 0.5" rgba="0.9 0.22 0.22 0.55"/>
    <site name="danger9" type="box" pos="16 44 5.5" size="0.5 0.5 1" rgba="0.9 0.22 0.22 0.55"/>
    <site name="spawn0" type="sphere" pos="25 25 3" size="0.35" rgba="1 0.6 0.2 0.6"/>
    <site name="goal0" type="sphere" pos="8 49 1" size="0.5" rgba="0.15 0.85 0.2 0.75"/>
  </worldbody>
  <keyframe>
    <key name="home" qpos="25 25 3" ctrl="25 25 3"/>
  </keyframe>
</mujoco>
