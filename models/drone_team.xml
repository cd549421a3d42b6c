<!-- The Drone Tag team: drone0 … drone3, each a body at the origin with slide joints droneK_x,
     droneK_y, droneK_z driven by position actuators of the same names (world coordinates; worlds put
     them in place with the keyframe "home"). Visual: meshes/drone.stl, a quadrotor written by
     `ropras3 world gen mesh drone`; collision: one flat box (half 0.2 x 0.2 x 0.06) covering the
     rotors. Needs <compiler meshdir> pointing at models/meshes and <option gravity="0 0 0"/>. -->
<mujoco>
  <asset>
    <mesh name="drone" file="drone.stl"/>
  </asset>
  <worldbody>
    <body name="drone0" pos="0 0 0">
      <joint name="drone0_x" type="slide" axis="1 0 0" damping="40"/>
      <joint name="drone0_y" type="slide" axis="0 1 0" damping="40"/>
      <joint name="drone0_z" type="slide" axis="0 0 1" damping="40"/>
      <geom name="drone0_hull" type="box" size="0.2 0.2 0.06" mass="1" rgba="1 0.8 0.1 0.15" group="3"/>
      <geom name="drone0_visual" type="mesh" mesh="drone" contype="0" conaffinity="0" mass="0"
            rgba="0.95 0.75 0.1 1"/>
    </body>
    <body name="drone1" pos="0 0 0">
      <joint name="drone1_x" type="slide" axis="1 0 0" damping="40"/>
      <joint name="drone1_y" type="slide" axis="0 1 0" damping="40"/>
      <joint name="drone1_z" type="slide" axis="0 0 1" damping="40"/>
      <geom name="drone1_hull" type="box" size="0.2 0.2 0.06" mass="1" rgba="1 0.8 0.1 0.15" group="3"/>
      <geom name="drone1_visual" type="mesh" mesh="drone" contype="0" conaffinity="0" mass="0"
            rgba="0.95 0.75 0.1 1"/>
    </body>
    <body name="drone2" pos="0 0 0">
      <joint name="drone2_x" type="slide" axis="1 0 0" damping="40"/>
      <joint name="drone2_y" type="slide" axis="0 1 0" damping="40"/>
      <joint name="drone2_z" type="slide" axis="0 0 1" damping="40"/>
      <geom name="drone2_hull" type="box" size="0.2 0.2 0.06" mass="1" rgba="1 0.8 0.1 0.15" group="3"/>
      <geom name="drone2_visual" type="mesh" mesh="drone" contype="0" conaffinity="0" mass="0"
            rgba="0.95 0.75 0.1 1"/>
    </body>
    <body name="drone3" pos="0 0 0">
      <joint name="drone3_x" type="slide" axis="1 0 0" damping="40"/>
      <joint name="drone3_y" type="slide" axis="0 1 0" damping="40"/>
      <joint name="drone3_z" type="slide" axis="0 0 1" damping="40"/>
      <geom name="drone3_hull" type="box" size="0.2 0.2 0.06" mass="1" rgba="1 0.8 0.1 0.15" group="3"/>
      <geom name="drone3_visual" type="mesh" mesh="drone" contype="0" conaffinity="0" mass="0"
            rgba="0.95 0.75 0.1 1"/>
    </body>
  </worldbody>
  <actuator>
    <position name="drone0_x" joint="drone0_x" kp="400" forcelimited="true" forcerange="-150 150"/>
    <position name="drone0_y" joint="drone0_y" kp="400" forcelimited="true" forcerange="-150 150"/>
    <position name="drone0_z" joint="drone0_z" kp="400" forcelimited="true" forcerange="-150 150"/>
    <position name="drone1_x" joint="drone1_x" kp="400" forcelimited="true" forcerange="-150 150"/>
    <position name="drone1_y" joint="drone1_y" kp="400" forcelimited="true" forcerange="-150 150"/>
    <position name="drone1_z" joint="drone1_z" kp="400" forcelimited="true" forcerange="-150 150"/>
    <position name="drone2_x" joint="drone2_x" kp="400" forcelimited="true" forcerange="-150 150"/>
    <position name="drone2_y" joint="drone2_y" kp="400" forcelimited="true" forcerange="-150 150"/>
    <position name="drone2_z" joint="drone2_z" kp="400" forcelimited="true" forcerange="-150 150"/>
    <position name="drone3_x" joint="drone3_x" kp="400" forcelimited="true" forcerange="-150 150"/>
    <position name="drone3_y" joint="drone3_y" kp="400" forcelimited="true" forcerange="-150 150"/>
    <position name="drone3_z" joint="drone3_z" kp="400" forcelimited="true" forcerange="-150 150"/>
  </actuator>
</mujoco>
