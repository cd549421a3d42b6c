<!-- The Drone Tag target: a mocap body (the environment moves it kinematically), green as in the
     paper's Figure 1. It never collides (contype = conaffinity = 0): capture is a distance test. -->
<mujoco>
  <worldbody>
    <body name="target" mocap="true" pos="15 25 2">
      <geom name="target_ball" type="sphere" size="0.3" contype="0" conaffinity="0"
            rgba="0.15 0.85 0.2 1"/>
    </body>
  </worldbody>
</mujoco>
