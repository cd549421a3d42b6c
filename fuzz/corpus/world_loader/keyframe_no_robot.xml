<mujoco>
  <custom>
    <text name="scenario" data="navigation"/>
    <numeric name="bounds" data="0 0 0 10 10 1"/>
    <numeric name="max_steps" data="3"/>
    
  </custom>
  <size nconmax="100"/>
  <worldbody>
    <geom name="floor" type="plane" pos="5 5 0" size="5 5 0.1"/>
    
    <site name="spawn0" type="sphere" pos="1 1 0.5" size="0.3"/>
    <site name="goal0" type="sphere" pos="8 8 0.5" size="0.5"/>
  </worldbody>
  
  <keyframe><key name="home" qpos="1 1"/></keyframe>
</mujoco>
