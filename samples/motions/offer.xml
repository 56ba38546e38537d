<?xml version="1.0" encoding="UTF-8"?>
<!-- The right hand opens palm up toward the listener: keyed by hand on the biped, relative to the standing pose. -->
<gesture-clip version="1" name="offer" function="offer" type="metaphoric" base="poses/standing.xml" intensity="0.7"
              description="the right hand opens palm up toward the listener">
  <phases ready="0.4" strokeStart="0.45" stroke="0.6" strokeEnd="0.95" relax="1.1"/>
  <key time="0"/>
  <key time="0.4">
    <joint name="upperarm_right" rotate="-30 0 -14"/>
    <joint name="forearm_right" rotate="-62 -60 0"/>
    <joint name="hand_right" rotate="12 0 0"/>
  </key>
  <key time="0.6">
    <joint name="upperarm_right" rotate="-42 0 -20"/>
    <joint name="forearm_right" rotate="-48 -75 0"/>
    <joint name="hand_right" rotate="18 0 0"/>
  </key>
  <key time="0.95">
    <joint name="upperarm_right" rotate="-40 0 -18"/>
    <joint name="forearm_right" rotate="-50 -75 0"/>
    <joint name="hand_right" rotate="15 0 0"/>
  </key>
  <key time="1.6"/>
</gesture-clip>
