<!-- The cuboid robot of the 3-D worlds (Random3D): include at the top level of a world whose
     <option gravity="0 0 0"/> (the robot is a holonomic abstraction; with gravity the z actuator
     would sag by m g / kp). Slide joints robot_x, robot_y, robot_z with position actuators of the
     same names; the body sits at the origin so joint positions are world coordinates. Gains as
     robot2d.xml. -->
<mujoco>
  <worldbody>
    <body name="robot" pos="0 0 0">
      <joint name="robot_x" type="slide" axis="1 0 0" damping="40"/>
      <joint name="robot_y" type="slide" axis="0 1 0" damping="40"/>
      <joint name="robot_z" type="slide" axis="0 0 1" damping="40"/>
      <geom name="robot_box" type="box" size="0.25 0.25 0.25" mass="1" rgba="1 0.55 0.05 1"/>
    </body>
  </worldbody>
  <actuator>
    <position name="robot_x" joint="robot_x" kp="400" forcelimited="true" forcerange="-150 150"/>
    <position name="robot_y" joint="robot_y" kp="400" forcelimited="true" forcerange="-150 150"/>
    <position name="robot_z" joint="robot_z" kp="400" forcelimited="true" forcerange="-150 150"/>
  </actuator>
</mujoco>
