<!-- Random3D "random3d_3" (SCENARIOS.md), written by `ropras3 world gen random3d --obstacles 300
     --dangers 10 --landmarks 24 --seed 3 --min-goal-moves 40`: do not edit by hand. The
     lattice is the integer points of [0, 50]^2 x [0, 6] (spawn at the centre, 25 25 3); obstacles fill
     whole unit cells around lattice points, so a lattice point is either inside an obstacle or 0.25 m
     clear of every face with the 0.25 m robot box; `bounds`, the box the robot's body stays in,
     is that lattice grown by 0.5 m (the walls' inner faces). The goal's shortest danger-free path from the spawn
     is 42 moves. -->
<mujoco model="random3d_3">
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
    <numeric name="goal_path_moves" data="42"/>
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
    <geom name="obstacle0" type="box" pos="10.5 20 3.5" size="1 0.5 1" material="obstacle"/>
    <geom name="obstacle1" type="box" pos="37 32 4" size="1.5 0.5 1.5" material="obstacle"/>
    <geom name="obstacle2" type="box" pos="30 36 6" size="0.5 0.5 0.5" material="obstacle"/>
    <geom name="obstacle3" type="box" pos="30 50 2.25" size="1.5 0.5 2.25" material="obstacle"/>
    <geom name="obstacle4" type="box" pos="10 36.5 6" size="0.5 1 0.5" material="obstacle"/>
    <geom name="obstacle5" type="box" pos="14.5 17.5 3" size="1 1 1.5" material="obstacle"/>
    <geom name="obstacle6" type="box" pos="30.5 19.5 1.75" size="1 1 1.75" material="obstacle"/>
    <geom name="obstacle7" type="box" pos="29 31 1.75" size="0.5 1.5 1.75" material="obstacle"/>
    <geom name="obstacle8" type="box" pos="30 39.5 3.25" size="0.5 1 3.25" material="obstacle"/>
    <geom name="obstacle9" type="box" pos="1 21 3.5" size="1.5 1.5 1" material="obstacle"/>
    <geom name="obstacle10" type="box" pos="44.5 9 2.75" size="1 1.5 2.75" material="obstacle"/>
    <geom name="obstacle11" type="box" pos="18 33 2.75" size="0.5 1.5 2.75" material="obstacle"/>
    <geom name="obstacle12" type="box" pos="20 29.5 3.5" size="0.5 1 1" material="obstacle"/>
    <geom name="obstacle13" type="box" pos="17 35 1.75" size="1.5 1.5 1.75" material="obstacle"/>
    <geom name="obstacle14" type="box" pos="14 26 5.5" size="1.5 0.5 1" material="obstacle"/>
    <geom name="obstacle15" type="box" pos="40.5 48.5 1.25" size="1 1 1.25" material="obstacle"/>
    <geom name="obstacle16" type="box" pos="3.5 28 4.5" size="1 1.5 1" material="obstacle"/>
    <geom name="obstacle17" type="box" pos="4 15.5 4" size="0.5 1 1.5" material="obstacle"/>
    <geom name="obstacle18" type="box" pos="2.5 17 5" size="1 0.5 0.5" material="obstacle"/>
    <geom name="obstacle19" type="box" pos="20 1.5 1.75" size="0.5 1 1.75" material="obstacle"/>
    <geom name="obstacle20" type="box" pos="26.5 35 0.75" size="1 0.5 0.75" material="obstacle"/>
    <geom name="obstacle21" type="box" pos="15.5 9 1.75" size="1 0.5 1.75" material="obstacle"/>
    <geom name="obstacle22" type="box" pos="28 18.5 4" size="1.5 1 0.5" material="obstacle"/>
    <geom name="obstacle23" type="box" pos="46 16.5 2.25" size="1.5 1 2.25" material="obstacle"/>
    <geom name="obstacle24" type="box" pos="38 22.5 1.75" size="0.5 1 1.75" material="obstacle"/>
    <geom name="obstacle25" type="box" pos="41.5 3.5 3.5" size="1 1 1" material="obstacle"/>
    <geom name="obstacle26" type="box" pos="39 20 2.25" size="0.5 0.5 2.25" material="obstacle"/>
    <geom name="obstacle27" type="box" pos="10 45.5 3.25" size="1.5 1 3.25" material="obstacle"/>
    <geom name="obstacle28" type="box" pos="3 28 1.25" size="1.5 0.5 1.25" material="obstacle"/>
    <geom name="obstacle29" type="box" pos="33.5 47 5.5" size="1 1.5 1" material="obstacle"/>
    <geom name="obstacle30" type="box" pos="24 14 1.75" size="1.5 1.5 1.75" material="obstacle"/>
    <geom name="obstacle31" type="box" pos="49 36 0.75" size="1.5 1.5 0.75" material="obstacle"/>
    <geom name="obstacle32" type="box" pos="6 22.5 1.25" size="0.5 1 1.25" material="obstacle"/>
    <geom name="obstacle33" type="box" pos="20 11 2.25" size="0.5 1.5 2.25" material="obstacle"/>
    <geom name="obstacle34" type="box" pos="46 2.5 3" size="1.5 1 1.5" material="obstacle"/>
    <geom name="obstacle35" type="box" pos="18 32 4.5" size="1.5 1.5 1" material="obstacle"/>
    <geom name="obstacle36" type="box" pos="8 43.5 3" size="0.5 1 0.5" material="obstacle"/>
    <geom name="obstacle37" type="box" pos="9.5 26.5 1.25" size="1 1 1.25" material="obstacle"/>
    <geom name="obstacle38" type="box" pos="25.5 34 2.75" size="1 0.5 2.75" material="obstacle"/>
    <geom name="obstacle39" type="box" pos="4 21 1.25" size="1.5 1.5 1.25" material="obstacle"/>
    <geom name="obstacle40" type="box" pos="35 42 0.75" size="1.5 0.5 0.75" material="obstacle"/>
    <geom name="obstacle41" type="box" pos="11 47.5 5" size="0.5 1 1.5" material="obstacle"/>
    <geom name="obstacle42" type="box" pos="9.5 47.5 3.25" size="1 1 3.25" material="obstacle"/>
    <geom name="obstacle43" type="box" pos="48 38.5 0.75" size="0.5 1 0.75" material="obstacle"/>
    <geom name="obstacle44" type="box" pos="12 21 2.25" size="0.5 1.5 2.25" material="obstacle"/>
    <geom name="obstacle45" type="box" pos="48.5 28.5 2.5" size="1 1 1" material="obstacle"/>
    <geom name="obstacle46" type="box" pos="2 19 5" size="1.5 1.5 1.5" material="obstacle"/>
    <geom name="obstacle47" type="box" pos="20 31.5 0.75" size="1.5 1 0.75" material="obstacle"/>
    <geom name="obstacle48" type="box" pos="40.5 16.5 4.5" size="1 1 1" material="obstacle"/>
    <geom name="obstacle49" type="box" pos="1.5 27.5 3.25" size="1 1 3.25" material="obstacle"/>
    <geom name="obstacle50" type="box" pos="1.5 38.5 1.25" size="1 1 1.25" material="obstacle"/>
    <geom name="obstacle51" type="box" pos="27.5 19.5 1.75" size="1 1 1.75" material="obstacle"/>
    <geom name="obstacle52" type="box" pos="15 35 4" size="1.5 1.5 1.5" material="obstacle"/>
    <geom name="obstacle53" type="box" pos="27 5 2.75" size="0.5 1.5 2.75" material="obstacle"/>
    <geom name="obstacle54" type="box" pos="38 38 4" size="1.5 0.5 0.5" material="obstacle"/>
    <geom name="obstacle55" type="box" pos="35.5 40.5 0.75" size="1 1 0.75" material="obstacle"/>
    <geom name="obstacle56" type="box" pos="32 30.5 1.75" size="0.5 1 1.75" material="obstacle"/>
    <geom name="obstacle57" type="box" pos="31 4.5 1.25" size="1.5 1 1.25" material="obstacle"/>
    <geom name="obstacle58" type="box" pos="44 14 4" size="1.5 0.5 1.5" material="obstacle"/>
    <geom name="obstacle59" type="box" pos="6 44.5 2.75" size="1.5 1 2.75" material="obstacle"/>
    <geom name="obstacle60" type="box" pos="5.5 49.5 2.75" size="1 1 2.75" material="obstacle"/>
    <geom name="obstacle61" type="box" pos="16.5 27.5 1.25" size="1 1 1.25" material="obstacle"/>
    <geom name="obstacle62" type="box" pos="3.5 45 4" size="1 1.5 1.5" material="obstacle"/>
    <geom name="obstacle63" type="box" pos="6 13.5 1.25" size="1.5 1 1.25" material="obstacle"/>
    <geom name="obstacle64" type="box" pos="14.5 44 2.25" size="1 0.5 2.25" material="obstacle"/>
    <geom name="obstacle65" type="box" pos="13 41.5 6" size="0.5 1 0.5" material="obstacle"/>
    <geom name="obstacle66" type="box" pos="46 20 0.75" size="1.5 1.5 0.75" material="obstacle"/>
    <geom name="obstacle67" type="box" pos="44 28 0.75" size="0.5 0.5 0.75" material="obstacle"/>
    <geom name="obstacle68" type="box" pos="33.5 2 3.25" size="1 1.5 3.25" material="obstacle"/>
    <geom name="obstacle69" type="box" pos="4 45 4.5" size="1.5 0.5 1" material="obstacle"/>
    <geom name="obstacle70" type="box" pos="37 29 2.25" size="1.5 1.5 2.25" material="obstacle"/>
    <geom name="obstacle71" type="box" pos="39 19 1.25" size="0.5 0.5 1.25" material="obstacle"/>
    <geom name="obstacle72" type="box" pos="28 46.5 2.75" size="1.5 1 2.75" material="obstacle"/>
    <geom name="obstacle73" type="box" pos="35.5 39 3" size="1 1.5 1.5" material="obstacle"/>
    <geom name="obstacle74" type="box" pos="43 17 5" size="0.5 1.5 0.5" material="obstacle"/>
    <geom name="obstacle75" type="box" pos="38 6 1.25" size="1.5 1.5 1.25" material="obstacle"/>
    <geom name="obstacle76" type="box" pos="16.5 43 2.75" size="1 1.5 2.75" material="obstacle"/>
    <geom name="obstacle77" type="box" pos="45 45 2.25" size="1.5 1.5 2.25" material="obstacle"/>
    <geom name="obstacle78" type="box" pos="35.5 12 1.25" size="1 1.5 1.25" material="obstacle"/>
    <geom name="obstacle79" type="box" pos="13.5 39 3" size="1 0.5 0.5" material="obstacle"/>
    <geom name="obstacle80" type="box" pos="25 6 3.25" size="0.5 0.5 3.25" material="obstacle"/>
    <geom name="obstacle81" type="box" pos="6 1.5 0.75" size="1.5 1 0.75" material="obstacle"/>
    <geom name="obstacle82" type="box" pos="3.5 12 0.75" size="1 0.5 0.75" material="obstacle"/>
    <geom name="obstacle83" type="box" pos="35 25 0.75" size="1.5 0.5 0.75" material="obstacle"/>
    <geom name="obstacle84" type="box" pos="41.5 3 1.25" size="1 1.5 1.25" material="obstacle"/>
    <geom name="obstacle85" type="box" pos="20.5 10 2.25" size="1 0.5 2.25" material="obstacle"/>
    <geom name="obstacle86" type="box" pos="31.5 15.5 2.75" size="1 1 2.75" material="obstacle"/>
    <geom name="obstacle87" type="box" pos="1 46 1.75" size="0.5 1.5 1.75" material="obstacle"/>
    <geom name="obstacle88" type="box" pos="47.5 40 2.25" size="1 1.5 2.25" material="obstacle"/>
    <geom name="obstacle89" type="box" pos="4 22.5 0.75" size="1.5 1 0.75" material="obstacle"/>
    <geom name="obstacle90" type="box" pos="15 39.5 1.75" size="1.5 1 1.75" material="obstacle"/>
    <geom name="obstacle91" type="box" pos="8 8 3.25" size="1.5 1.5 3.25" material="obstacle"/>
    <geom name="obstacle92" type="box" pos="32 48 0.75" size="1.5 0.5 0.75" material="obstacle"/>
    <geom name="obstacle93" type="box" pos="32 17.5 1.25" size="1.5 1 1.25" material="obstacle"/>
    <geom name="obstacle94" type="box" pos="26.5 13.5 2.25" size="1 1 2.25" material="obstacle"/>
    <geom name="obstacle95" type="box" pos="18.5 45.5 1.25" size="1 1 1.25" material="obstacle"/>
    <geom name="obstacle96" type="box" pos="17 6 3.25" size="0.5 1.5 3.25" material="obstacle"/>
    <geom name="obstacle97" type="box" pos="14 24 1.75" size="1.5 1.5 1.75" material="obstacle"/>
    <geom name="obstacle98" type="box" pos="33 44.5 1.75" size="1.5 1 1.75" material="obstacle"/>
    <geom name="obstacle99" type="box" pos="1 7.5 5.5" size="1.5 1 1" material="obstacle"/>
    <geom name="obstacle100" type="box" pos="50 11.5 5.5" size="0.5 1 1" material="obstacle"/>
    <geom name="obstacle101" type="box" pos="25.5 8 2.75" size="1 0.5 2.75" material="obstacle"/>
    <geom name="obstacle102" type="box" pos="24.5 28 1.75" size="1 0.5 1.75" material="obstacle"/>
    <geom name="obstacle103" type="box" pos="49 3.5 1.25" size="0.5 1 1.25" material="obstacle"/>
    <geom name="obstacle104" type="box" pos="1 22 2" size="1.5 1.5 0.5" material="obstacle"/>
    <geom name="obstacle105" type="box" pos="23 32 0.75" size="0.5 1.5 0.75" material="obstacle"/>
    <geom name="obstacle106" type="box" pos="41 38 4" size="0.5 1.5 0.5" material="obstacle"/>
    <geom name="obstacle107" type="box" pos="29 41 1.75" size="1.5 1.5 1.75" material="obstacle"/>
    <geom name="obstacle108" type="box" pos="5.5 28 5" size="1 0.5 1.5" material="obstacle"/>
    <geom name="obstacle109" type="box" pos="40 37 1.75" size="0.5 0.5 1.75" material="obstacle"/>
    <geom name="obstacle110" type="box" pos="19 46 0.75" size="1.5 1.5 0.75" material="obstacle"/>
    <geom name="obstacle111" type="box" pos="32 19 1.75" size="0.5 0.5 1.75" material="obstacle"/>
    <geom name="obstacle112" type="box" pos="22 6 2.25" size="1.5 1.5 2.25" material="obstacle"/>
    <geom name="obstacle113" type="box" pos="4 5 3.25" size="1.5 0.5 3.25" material="obstacle"/>
    <geom name="obstacle114" type="box" pos="31.5 16 3" size="1 1.5 0.5" material="obstacle"/>
    <geom name="obstacle115" type="box" pos="42 44.5 2.75" size="0.5 1 2.75" material="obstacle"/>
    <geom name="obstacle116" type="box" pos="5 25 0.75" size="0.5 0.5 0.75" material="obstacle"/>
    <geom name="obstacle117" type="box" pos="38 45.5 0.75" size="0.5 1 0.75" material="obstacle"/>
    <geom name="obstacle118" type="box" pos="28 48 1.25" size="0.5 0.5 1.25" material="obstacle"/>
    <geom name="obstacle119" type="box" pos="30.5 1.5 5.5" size="1 1 1" material="obstacle"/>
    <geom name="obstacle120" type="box" pos="46 47 5.5" size="1.5 0.5 1" material="obstacle"/>
    <geom name="obstacle121" type="box" pos="12.5 39 5" size="1 0.5 0.5" material="obstacle"/>
    <geom name="obstacle122" type="box" pos="5 48 3" size="1.5 0.5 1.5" material="obstacle"/>
    <geom name="obstacle123" type="box" pos="46.5 31 5" size="1 1.5 1.5" material="obstacle"/>
    <geom name="obstacle124" type="box" pos="9 17 1.25" size="0.5 1.5 1.25" material="obstacle"/>
    <geom name="obstacle125" type="box" pos="19 47.5 1.75" size="1.5 1 1.75" material="obstacle"/>
    <geom name="obstacle126" type="box" pos="11 30.5 2.25" size="1.5 1 2.25" material="obstacle"/>
    <geom name="obstacle127" type="box" pos="34 21.5 2.25" size="0.5 1 2.25" material="obstacle"/>
    <geom name="obstacle128" type="box" pos="6 42 5" size="0.5 1.5 1.5" material="obstacle"/>
    <geom name="obstacle129" type="box" pos="7.5 26 3.5" size="1 1.5 1" material="obstacle"/>
    <geom name="obstacle130" type="box" pos="33.5 40 5" size="1 1.5 0.5" material="obstacle"/>
    <geom name="obstacle131" type="box" pos="36 18 4.5" size="1.5 0.5 1" material="obstacle"/>
    <geom name="obstacle132" type="box" pos="25 37 3.25" size="1.5 1.5 3.25" material="obstacle"/>
    <geom name="obstacle133" type="box" pos="26 46 0.75" size="1.5 0.5 0.75" material="obstacle"/>
    <geom name="obstacle134" type="box" pos="34.5 33.5 4" size="1 1 1.5" material="obstacle"/>
    <geom name="obstacle135" type="box" pos="10.5 22 1.25" size="1 1.5 1.25" material="obstacle"/>
    <geom name="obstacle136" type="box" pos="39 28.5 3.5" size="0.5 1 1" material="obstacle"/>
    <geom name="obstacle137" type="box" pos="1 38.5 0.75" size="0.5 1 0.75" material="obstacle"/>
    <geom name="obstacle138" type="box" pos="9 41 2.25" size="0.5 0.5 2.25" material="obstacle"/>
    <geom name="obstacle139" type="box" pos="15 48.5 5" size="1.5 1 1.5" material="obstacle"/>
    <geom name="obstacle140" type="box" pos="4.5 9 1.25" size="1 0.5 1.25" material="obstacle"/>
    <geom name="obstacle141" type="box" pos="37.5 35 2.75" size="1 1.5 2.75" material="obstacle"/>
    <geom name="obstacle142" type="box" pos="31.5 49.5 1.25" size="1 1 1.25" material="obstacle"/>
    <geom name="obstacle143" type="box" pos="9 48 3.25" size="1.5 0.5 3.25" material="obstacle"/>
    <geom name="obstacle144" type="box" pos="22 13.5 5.5" size="0.5 1 1" material="obstacle"/>
    <geom name="obstacle145" type="box" pos="37 18.5 3.25" size="1.5 1 3.25" material="obstacle"/>
    <geom name="obstacle146" type="box" pos="45 5 1.75" size="1.5 0.5 1.75" material="obstacle"/>
    <geom name="obstacle147" type="box" pos="15.5 38 1.25" size="1 0.5 1.25" material="obstacle"/>
    <geom name="obstacle148" type="box" pos="35.5 19 4" size="1 1.5 0.5" material="obstacle"/>
    <geom name="obstacle149" type="box" pos="23.5 4.5 5.5" size="1 1 1" material="obstacle"/>
    <geom name="obstacle150" type="box" pos="27 8 4" size="0.5 1.5 1.5" material="obstacle"/>
    <geom name="obstacle151" type="box" pos="16.5 9.5 2.75" size="1 1 2.75" material="obstacle"/>
    <geom name="obstacle152" type="box" pos="15 48.5 2" size="1.5 1 0.5" material="obstacle"/>
    <geom name="obstacle153" type="box" pos="41 25.5 2" size="1.5 1 0.5" material="obstacle"/>
    <geom name="obstacle154" type="box" pos="24 3 1.75" size="0.5 0.5 1.75" material="obstacle"/>
    <geom name="obstacle155" type="box" pos="3 3 2.75" size="1.5 0.5 2.75" material="obstacle"/>
    <geom name="obstacle156" type="box" pos="43 43 0.75" size="1.5 1.5 0.75" material="obstacle"/>
    <geom name="obstacle157" type="box" pos="2 26.5 1.25" size="1.5 1 1.25" material="obstacle"/>
    <geom name="obstacle158" type="box" pos="1 14 2.75" size="0.5 1.5 2.75" material="obstacle"/>
    <geom name="obstacle159" type="box" pos="40 36 1.25" size="1.5 1.5 1.25" material="obstacle"/>
    <geom name="obstacle160" type="box" pos="10.5 20 1.75" size="1 0.5 1.75" material="obstacle"/>
    <geom name="obstacle161" type="box" pos="34.5 1.5 0.75" size="1 1 0.75" material="obstacle"/>
    <geom name="obstacle162" type="box" pos="37 33.5 0.75" size="0.5 1 0.75" material="obstacle"/>
    <geom name="obstacle163" type="box" pos="44 34 3.25" size="0.5 0.5 3.25" material="obstacle"/>
    <geom name="obstacle164" type="box" pos="31 2 2.25" size="0.5 0.5 2.25" material="obstacle"/>
    <geom name="obstacle165" type="box" pos="34.5 40 2.25" size="1 1.5 2.25" material="obstacle"/>
    <geom name="obstacle166" type="box" pos="3 5 1.75" size="1.5 0.5 1.75" material="obstacle"/>
    <geom name="obstacle167" type="box" pos="31 30 0.75" size="1.5 1.5 0.75" material="obstacle"/>
    <geom name="obstacle168" type="box" pos="9.5 40 3" size="1 0.5 1.5" material="obstacle"/>
    <geom name="obstacle169" type="box" pos="3 38 3.5" size="0.5 1.5 1" material="obstacle"/>
    <geom name="obstacle170" type="box" pos="11.5 35 4" size="1 1.5 0.5" material="obstacle"/>
    <geom name="obstacle171" type="box" pos="35 6 3.5" size="0.5 0.5 1" material="obstacle"/>
    <geom name="obstacle172" type="box" pos="50 46 4" size="0.5 0.5 1.5" material="obstacle"/>
    <geom name="obstacle173" type="box" pos="21 29 1.25" size="0.5 1.5 1.25" material="obstacle"/>
    <geom name="obstacle174" type="box" pos="12.5 33 2.75" size="1 0.5 2.75" material="obstacle"/>
    <geom name="obstacle175" type="box" pos="44 23 1.75" size="0.5 1.5 1.75" material="obstacle"/>
    <geom name="obstacle176" type="box" pos="43 24 1.25" size="1.5 0.5 1.25" material="obstacle"/>
    <geom name="obstacle177" type="box" pos="29 42.5 0.75" size="0.5 1 0.75" material="obstacle"/>
    <geom name="obstacle178" type="box" pos="28 28 4.5" size="1.5 0.5 1" material="obstacle"/>
    <geom name="obstacle179" type="box" pos="24 17.5 0.75" size="1.5 1 0.75" material="obstacle"/>
    <geom name="obstacle180" type="box" pos="11 27.5 2.75" size="1.5 1 2.75" material="obstacle"/>
    <geom name="obstacle181" type="box" pos="10 48.5 2.75" size="0.5 1 2.75" material="obstacle"/>
    <geom name="obstacle182" type="box" pos="6 19 2.25" size="1.5 0.5 2.25" material="obstacle"/>
    <geom name="obstacle183" type="box" pos="34.5 47 1.25" size="1 0.5 1.25" material="obstacle"/>
    <geom name="obstacle184" type="box" pos="46 21.5 3.5" size="1.5 1 1" material="obstacle"/>
    <geom name="obstacle185" type="box" pos="45 42 3.25" size="0.5 0.5 3.25" material="obstacle"/>
    <geom name="obstacle186" type="box" pos="19.5 35 5" size="1 0.5 0.5" material="obstacle"/>
    <geom name="obstacle187" type="box" pos="48 16 2.75" size="0.5 1.5 2.75" material="obstacle"/>
    <geom name="obstacle188" type="box" pos="22 11 2.25" size="1.5 0.5 2.25" material="obstacle"/>
    <geom name="obstacle189" type="box" pos="46 13.5 1.25" size="0.5 1 1.25" material="obstacle"/>
    <geom name="obstacle190" type="box" pos="38 14 3.25" size="0.5 1.5 3.25" material="obstacle"/>
    <geom name="obstacle191" type="box" pos="39.5 38 2" size="1 1.5 0.5" material="obstacle"/>
    <geom name="obstacle192" type="box" pos="3 33.5 0.75" size="0.5 1 0.75" material="obstacle"/>
    <geom name="obstacle193" type="box" pos="36.5 2 2.75" size="1 1.5 2.75" material="obstacle"/>
    <geom name="obstacle194" type="box" pos="18.5 7.5 2.25" size="1 1 2.25" material="obstacle"/>
    <geom name="obstacle195" type="box" pos="12 48 5" size="0.5 0.5 0.5" material="obstacle"/>
    <geom name="obstacle196" type="box" pos="28 49 0.75" size="1.5 1.5 0.75" material="obstacle"/>
    <geom name="obstacle197" type="box" pos="11 15.5 1.25" size="0.5 1 1.25" material="obstacle"/>
    <geom name="obstacle198" type="box" pos="2 34 2" size="1.5 1.5 0.5" material="obstacle"/>
    <geom name="obstacle199" type="box" pos="17.5 18 3.25" size="1 0.5 3.25" material="obstacle"/>
    <geom name="obstacle200" type="box" pos="41 42 1.25" size="0.5 1.5 1.25" material="obstacle"/>
    <geom name="obstacle201" type="box" pos="29 8.5 2.75" size="1.5 1 2.75" material="obstacle"/>
    <geom name="obstacle202" type="box" pos="25.5 0.5 3.25" size="1 1 3.25" material="obstacle"/>
    <geom name="obstacle203" type="box" pos="47 48 1.25" size="1.5 1.5 1.25" material="obstacle"/>
    <geom name="obstacle204" type="box" pos="2 44 3.25" size="0.5 0.5 3.25" material="obstacle"/>
    <geom name="obstacle205" type="box" pos="17 3 3.5" size="1.5 1.5 1" material="obstacle"/>
    <geom name="obstacle206" type="box" pos="41.5 27.5 1.75" size="1 1 1.75" material="obstacle"/>
    <geom name="obstacle207" type="box" pos="17 48 3.25" size="1.5 1.5 3.25" material="obstacle"/>
    <geom name="obstacle208" type="box" pos="24 37.5 2.75" size="1.5 1 2.75" material="obstacle"/>
    <geom name="obstacle209" type="box" pos="3 20 0.75" size="0.5 0.5 0.75" material="obstacle"/>
    <geom name="obstacle210" type="box" pos="34.5 18.5 1.25" size="1 1 1.25" material="obstacle"/>
    <geom name="obstacle211" type="box" pos="21 8.5 5" size="1.5 1 1.5" material="obstacle"/>
    <geom name="obstacle212" type="box" pos="23 9 4" size="1.5 1.5 1.5" material="obstacle"/>
    <geom name="obstacle213" type="box" pos="19.5 13 5" size="1 1.5 1.5" material="obstacle"/>
    <geom name="obstacle214" type="box" pos="47.5 4 2.75" size="1 0.5 2.75" material="obstacle"/>
    <geom name="obstacle215" type="box" pos="29 1 5" size="1.5 0.5 1.5" material="obstacle"/>
    <geom name="obstacle216" type="box" pos="0 31 1.75" size="0.5 1.5 1.75" material="obstacle"/>
    <geom name="obstacle217" type="box" pos="34 27 3.25" size="1.5 1.5 3.25" material="obstacle"/>
    <geom name="obstacle218" type="box" pos="44 1.5 0.75" size="1.5 1 0.75" material="obstacle"/>
    <geom name="obstacle219" type="box" pos="49 17 1.75" size="1.5 1.5 1.75" material="obstacle"/>
    <geom name="obstacle220" type="box" pos="28 37 3.25" size="0.5 1.5 3.25" material="obstacle"/>
    <geom name="obstacle221" type="box" pos="38 6 2.5" size="0.5 1.5 1" material="obstacle"/>
    <geom name="obstacle222" type="box" pos="11 37.5 2.25" size="1.5 1 2.25" material="obstacle"/>
    <geom name="obstacle223" type="box" pos="37 31.5 1.25" size="0.5 1 1.25" material="obstacle"/>
    <geom name="obstacle224" type="box" pos="7 8 0.75" size="0.5 0.5 0.75" material="obstacle"/>
    <geom name="obstacle225" type="box" pos="36 48 1.75" size="1.5 1.5 1.75" material="obstacle"/>
    <geom name="obstacle226" type="box" pos="3 38.5 2.75" size="0.5 1 2.75" material="obstacle"/>
    <geom name="obstacle227" type="box" pos="0.5 21.5 0.75" size="1 1 0.75" material="obstacle"/>
    <geom name="obstacle228" type="box" pos="40.5 10 1.75" size="1 1.5 1.75" material="obstacle"/>
    <geom name="obstacle229" type="box" pos="27 30.5 4.5" size="0.5 1 1" material="obstacle"/>
    <geom name="obstacle230" type="box" pos="9.5 10.5 2.75" size="1 1 2.75" material="obstacle"/>
    <geom name="obstacle231" type="box" pos="15 50 4.5" size="0.5 0.5 1" material="obstacle"/>
    <geom name="obstacle232" type="box" pos="9 45 1.75" size="1.5 0.5 1.75" material="obstacle"/>
    <geom name="obstacle233" type="box" pos="28 18.5 2.75" size="1.5 1 2.75" material="obstacle"/>
    <geom name="obstacle234" type="box" pos="5.5 21.5 1.25" size="1 1 1.25" material="obstacle"/>
    <geom name="obstacle235" type="box" pos="14.5 48 5.5" size="1 0.5 1" material="obstacle"/>
    <geom name="obstacle236" type="box" pos="48 15 2.75" size="0.5 0.5 2.75" material="obstacle"/>
    <geom name="obstacle237" type="box" pos="45 30 3.25" size="1.5 0.5 3.25" material="obstacle"/>
    <geom name="obstacle238" type="box" pos="2 30 5.5" size="0.5 0.5 1" material="obstacle"/>
    <geom name="obstacle239" type="box" pos="27 21 3.25" size="1.5 0.5 3.25" material="obstacle"/>
    <geom name="obstacle240" type="box" pos="36 34 1.25" size="1.5 0.5 1.25" material="obstacle"/>
    <geom name="obstacle241" type="box" pos="20.5 43.5 4.5" size="1 1 1" material="obstacle"/>
    <geom name="obstacle242" type="box" pos="46 6.5 3.25" size="1.5 1 3.25" material="obstacle"/>
    <geom name="obstacle243" type="box" pos="34 15 2.25" size="0.5 0.5 2.25" material="obstacle"/>
    <geom name="obstacle244" type="box" pos="44 40.5 5" size="1.5 1 0.5" material="obstacle"/>
    <geom name="obstacle245" type="box" pos="12.5 29 3.25" size="1 1.5 3.25" material="obstacle"/>
    <geom name="obstacle246" type="box" pos="49 6.5 2.75" size="0.5 1 2.75" material="obstacle"/>
    <geom name="obstacle247" type="box" pos="10 5 1.25" size="0.5 1.5 1.25" material="obstacle"/>
    <geom name="obstacle248" type="box" pos="25.5 40 4" size="1 0.5 0.5" material="obstacle"/>
    <geom name="obstacle249" type="box" pos="36 35 1.75" size="0.5 1.5 1.75" material="obstacle"/>
    <geom name="obstacle250" type="box" pos="30.5 26 1.25" size="1 0.5 1.25" material="obstacle"/>
    <geom name="obstacle251" type="box" pos="24.5 32 4.5" size="1 1.5 1" material="obstacle"/>
    <geom name="obstacle252" type="box" pos="19 35.5 2.25" size="0.5 1 2.25" material="obstacle"/>
    <geom name="obstacle253" type="box" pos="5 12 2.5" size="1.5 0.5 1" material="obstacle"/>
    <geom name="obstacle254" type="box" pos="20 4 1.75" size="0.5 0.5 1.75" material="obstacle"/>
    <geom name="obstacle255" type="box" pos="34 36.5 1.75" size="0.5 1 1.75" material="obstacle"/>
    <geom name="obstacle256" type="box" pos="40 37 1.75" size="0.5 0.5 1.75" material="obstacle"/>
    <geom name="obstacle257" type="box" pos="18.5 35 2" size="1 1.5 0.5" material="obstacle"/>
    <geom name="obstacle258" type="box" pos="19.5 36 2.25" size="1 0.5 2.25" material="obstacle"/>
    <geom name="obstacle259" type="box" pos="27.5 17 5.5" size="1 1.5 1" material="obstacle"/>
    <geom name="obstacle260" type="box" pos="18 0 1.75" size="0.5 0.5 1.75" material="obstacle"/>
    <geom name="obstacle261" type="box" pos="37.5 15 6" size="1 1.5 0.5" material="obstacle"/>
    <geom name="obstacle262" type="box" pos="48 28 5" size="1.5 0.5 0.5" material="obstacle"/>
    <geom name="obstacle263" type="box" pos="36 44 2.25" size="0.5 1.5 2.25" material="obstacle"/>
    <geom name="obstacle264" type="box" pos="44 11 1.75" size="0.5 0.5 1.75" material="obstacle"/>
    <geom name="obstacle265" type="box" pos="24 49 5.5" size="1.5 0.5 1" material="obstacle"/>
    <geom name="obstacle266" type="box" pos="45 37.5 1.25" size="0.5 1 1.25" material="obstacle"/>
    <geom name="obstacle267" type="box" pos="8.5 11 1.75" size="1 1.5 1.75" material="obstacle"/>
    <geom name="obstacle268" type="box" pos="36 24 0.75" size="1.5 1.5 0.75" material="obstacle"/>
    <geom name="obstacle269" type="box" pos="37 31.5 4" size="1.5 1 1.5" material="obstacle"/>
    <geom name="obstacle270" type="box" pos="50 37.5 2.5" size="0.5 1 1" material="obstacle"/>
    <geom name="obstacle271" type="box" pos="43 35 2.5" size="0.5 0.5 1" material="obstacle"/>
    <geom name="obstacle272" type="box" pos="37 31 1.75" size="1.5 1.5 1.75" material="obstacle"/>
    <geom name="obstacle273" type="box" pos="7 46 2.75" size="1.5 0.5 2.75" material="obstacle"/>
    <geom name="obstacle274" type="box" pos="2.5 18 2.25" size="1 1.5 2.25" material="obstacle"/>
    <geom name="obstacle275" type="box" pos="18 20.5 1.25" size="0.5 1 1.25" material="obstacle"/>
    <geom name="obstacle276" type="box" pos="34 33.5 2" size="1.5 1 0.5" material="obstacle"/>
    <geom name="obstacle277" type="box" pos="27 6 4" size="0.5 1.5 1.5" material="obstacle"/>
    <geom name="obstacle278" type="box" pos="11.5 38.5 1.25" size="1 1 1.25" material="obstacle"/>
    <geom name="obstacle279" type="box" pos="10 15 2.25" size="1.5 1.5 2.25" material="obstacle"/>
    <geom name="obstacle280" type="box" pos="41 35 1.75" size="1.5 0.5 1.75" material="obstacle"/>
    <geom name="obstacle281" type="box" pos="20 11 2" size="1.5 0.5 0.5" material="obstacle"/>
    <geom name="obstacle282" type="box" pos="21 6.5 0.75" size="1.5 1 0.75" material="obstacle"/>
    <geom name="obstacle283" type="box" pos="14.5 40 0.75" size="1 0.5 0.75" material="obstacle"/>
    <geom name="obstacle284" type="box" pos="46 49.5 1.25" size="1.5 1 1.25" material="obstacle"/>
    <geom name="obstacle285" type="box" pos="31.5 32.5 1.75" size="1 1 1.75" material="obstacle"/>
    <geom name="obstacle286" type="box" pos="35 18.5 2.75" size="1.5 1 2.75" material="obstacle"/>
    <geom name="obstacle287" type="box" pos="22.5 42.5 1.25" size="1 1 1.25" material="obstacle"/>
    <geom name="obstacle288" type="box" pos="15.5 15 2.75" size="1 0.5 2.75" material="obstacle"/>
    <geom name="obstacle289" type="box" pos="32.5 33 1.75" size="1 1.5 1.75" material="obstacle"/>
    <geom name="obstacle290" type="box" pos="23 35 0.75" size="1.5 1.5 0.75" material="obstacle"/>
    <geom name="obstacle291" type="box" pos="35.5 14 3.25" size="1 0.5 3.25" material="obstacle"/>
    <geom name="obstacle292" type="box" pos="37.5 21.5 2" size="1 1 0.5" material="obstacle"/>
    <geom name="obstacle293" type="box" pos="24.5 30 3.5" size="1 1.5 1" material="obstacle"/>
    <geom name="obstacle294" type="box" pos="4 5.5 2.75" size="0.5 1 2.75" material="obstacle"/>
    <geom name="obstacle295" type="box" pos="45 29 3" size="1.5 0.5 1.5" material="obstacle"/>
    <geom name="obstacle296" type="box" pos="40.5 27 4" size="1 0.5 1.5" material="obstacle"/>
    <geom name="obstacle297" type="box" pos="31 46 1.25" size="1.5 0.5 1.25" material="obstacle"/>
    <geom name="obstacle298" type="box" pos="45 7 1.25" size="1.5 0.5 1.25" material="obstacle"/>
    <geom name="obstacle299" type="box" pos="42 14 4" size="1.5 0.5 0.5" material="obstacle"/>
    <site name="landmark0" type="box" pos="13.5 36.5 4.5" size="1 1 1" rgba="0.85 0.2 0.85 0.55"/>
    <site name="landmark1" type="box" pos="12.5 34.5 1.5" size="1 1 1" rgba="0.85 0.2 0.85 0.55"/>
    <site name="landmark2" type="box" pos="26.5 15.5 4.5" size="1 1 1" rgba="0.85 0.2 0.85 0.55"/>
    <site name="landmark3" type="box" pos="3.5 19.5 4.5" size="1 1 1" rgba="0.85 0.2 0.85 0.55"/>
    <site name="landmark4" type="box" pos="9.5 21.5 4.5" size="1 1 1" rgba="0.85 0.2 0.85 0.55"/>
    <site name="landmark5" type="box" pos="24.5 33.5 4.5" size="1 1 1" rgba="0.85 0.2 0.85 0.55"/>
    <site name="landmark6" type="box" pos="27.5 12.5 3.5" size="1 1 1" rgba="0.85 0.2 0.85 0.55"/>
    <site name="landmark7" type="box" pos="26.5 45.5 1.5" size="1 1 1" rgba="0.85 0.2 0.85 0.55"/>
    <site name="landmark8" type="box" pos="41.5 27.5 5.5" size="1 1 1" rgba="0.85 0.2 0.85 0.55"/>
    <site name="landmark9" type="box" pos="9.5 46.5 2.5" size="1 1 1" rgba="0.85 0.2 0.85 0.55"/>
    <site name="landmark10" type="box" pos="18.5 21.5 5.5" size="1 1 1" rgba="0.85 0.2 0.85 0.55"/>
    <site name="landmark11" type="box" pos="28.5 32.5 5.5" size="1 1 1" rgba="0.85 0.2 0.85 0.55"/>
    <site name="landmark12" type="box" pos="43.5 40.5 4.5" size="1 1 1" rgba="0.85 0.2 0.85 0.55"/>
    <site name="landmark13" type="box" pos="29.5 43.5 5.5" size="1 1 1" rgba="0.85 0.2 0.85 0.55"/>
    <site name="landmark14" type="box" pos="41.5 38.5 5.5" size="1 1 1" rgba="0.85 0.2 0.85 0.55"/>
    <site name="landmark15" type="box" pos="36.5 1.5 2.5" size="1 1 1" rgba="0.85 0.2 0.85 0.55"/>
    <site name="landmark16" type="box" pos="34.5 47.5 1.5" size="1 1 1" rgba="0.85 0.2 0.85 0.55"/>
    <site name="landmark17" type="box" pos="38.5 1.5 3.5" size="1 1 1" rgba="0.85 0.2 0.85 0.55"/>
    <site name="landmark18" type="box" pos="31.5 4.5 3.5" size="1 1 1" rgba="0.85 0.2 0.85 0.55"/>
    <site name="landmark19" type="box" pos="17.5 13.5 4.5" size="1 1 1" rgba="0.85 0.2 0.85 0.55"/>
    <site name="landmark20" type="box" pos="49.5 32.5 2.5" size="1 1 1" rgba="0.85 0.2 0.85 0.55"/>
    <site name="landmark21" type="box" pos="48.5 43.5 5.5" size="1 1 1" rgba="0.85 0.2 0.85 0.55"/>
    <site name="landmark22" type="box" pos="35.5 9.5 4.5" size="1 1 1" rgba="0.85 0.2 0.85 0.55"/>
    <site name="landmark23" type="box" pos="5.5 6.5 4.5" size="1 1 1" rgba="0.85 0.2 0.85 0.55"/>
    <site name="danger0" type="box" pos="23 29.5 6" size="0.5 1 0.5" rgba="0.9 0.22 0.22 0.55"/>
    <site name="danger1" type="box" pos="18.5 15.5 5.5" size="1 1 1" rgba="0.9 0.22 0.22 0.55"/>
    <site name="danger2" type="box" pos="32 36.5 3.5" size="0.5 1 1" rgba="0.9 0.22 0.22 0.55"/>
    <site name="danger3" type="box" pos="8.5 14 1.5" size="1 0.5 1" rgba="0.9 0.22 0.22 0.55"/>
    <site name="danger4" type="box" pos="49.5 21 5" size="1 0.5 0.5" rgba="0.9 0.22 0.22 0.55"/>
    <site name="danger5" type="box" pos="2.5 35.5 1" size="1 1 0.5" rgba="0.9 0.22 0.22 0.55"/>
    <site name="danger6" type="box" pos="1 29 1" size="0.5 0.5 0.5" rgba="0.9 0.22 0.22 0.55"/>
    <site name="danger7" type="box" pos="5 48 1" size="0.5 0.5 0.5" rgba="0.9 0.22 0.22 0.55"/>
    <site name="danger8" type="box" pos="24.5 22.5 2.5" size="1 1 1" rgba="0.9 0.22 0.22 0.55"/>
    <site name="danger9" type="box" pos="7 3 2.5" size="0.5 0.5 1" rgba="0.9 0.22 0.22 0.55"/>
    <site name="spawn0" type="sphere" pos="25 25 3" size="0.35" rgba="1 0.6 0.2 0.6"/>
    <site name="goal0" type="sphere" pos="2 8 1" size="0.5" rgba="0.15 0.85 0.2 0.75"/>
  </worldbody>
  <keyframe>
    <key name="home" qpos="25 25 3" ctrl="25 25 3"/>
  </keyframe>
</mujoco>
