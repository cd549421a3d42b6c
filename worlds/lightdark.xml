<!-- Light-Dark (placeholder geometry for the foundation; the full world comes with the worlds issue) -->
<mujoco model="lightdark">
  <visual><global offwidth="1280" offheight="960"/></visual>
  <worldbody>
    <light pos="4 4 10" dir="0 0 -1"/>
    <geom name="floor" type="plane" pos="4 4 0" size="4 4 0.1" rgba="0.7 0.7 0.8 1"/>
    <site name="light0" type="box" pos="6 4 0.01" size="0.3 4 0.01" rgba="0.8 0.2 0.8 0.8"/>
    <site name="goal0" type="sphere" pos="1.5 6.5 0.5" size="0.5" rgba="0.2 0.8 0.2 0.7"/>
    <body name="robot" pos="0 0 0.25">
      <joint name="robot_x" type="slide" axis="1 0 0"/>
      <joint name="robot_y" type="slide" axis="0 1 0"/>
      <geom type="box" size="0.2 0.2 0.2" rgba="1 0.55 0 1" mass="1"/>
    </body>
  </worldbody>
  <actuator>
    <position name="robot_x" joint="robot_x" kp="50"/>
    <position name="robot_y" joint="robot_y" kp="50"/>
  </actuator>
</mujoco>
