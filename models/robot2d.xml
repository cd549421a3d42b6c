<!-- The cuboid robot of the 2-D worlds (Light-Dark, Maze2D): include at the top level of a world.
     Slide joints robot_x, robot_y, each driven by a position actuator of the same name, so the
     environment commands the next waypoint. The body sits at x = y = 0 (joint positions are world
     coordinates) and z = 0.5, the 2-D robot's centre height. kp 400 with critical damping (joint
     damping 40 on mass 1) settles a 1 m step in about 0.3 s; the force limit keeps a push into a
     wall from driving the box through it. -->
<mujoco>
  <worldbody>
    <body name="robot" pos="0 0 0.5">
      <joint name="robot_x" type="slide" axis="1 0 0" damping="40"/>
      <joint name="robot_y" type="slide" axis="0 1 0" damping="40"/>
      <geom name="robot_box" type="box" size="0.25 0.25 0.25" mass="1" rgba="1 0.55 0.05 1"/>
    </body>
  </worldbody>
  <actuator>
    <position name="robot_x" joint="robot_x" kp="400" forcelimited="true" forcerange="-150 150"/>
    <position name="robot_y" joint="robot_y" kp="400" forcelimited="true" forcerange="-150 150"/>
  </actuator>
</mujoco>
