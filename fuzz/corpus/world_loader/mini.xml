<mujoco>
  <custom>
    <text name="scenario" data="navigation"/>
    <numeric name="bounds" data="0 0 0 10 10 1"/>
    <numeric name="max_steps" data="3"/>
  </custom>
  <worldbody>
    <geom name="floor" type="plane" pos="5 5 0" size="5 5 0.1"/>
    <body name="robot" pos="0 0 0.5">
      <joint name="robot_x" type="slide" axis="1 0 0" damping="40"/>
      <joint name="robot_y" type="slide" axis="0 1 0" damping="40"/>
      <geom type="box" size="0.25 0.25 0.25" mass="1"/>
    </body>
    <site name="spawn0" type="sphere" pos="1 1 0.5" size="0.3"/>
    <site name="goal0" type="sphere" pos="8 8 0.5" size="0.5"/>
    <geom type="box" pos="5 5 0.5" size="1 1 0.5"/>
  </worldbody>
  <actuator>
    <position name="robot_x" joint="robot_x" kp="400"/>
    <position name="robot_y" joint="robot_y" kp="400"/>
  </actuator>
</mujoco>
