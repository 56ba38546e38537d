<?xml version="1.0" encoding="UTF-8"?>
<!-- A short down stroke of the right hand on the stressed word: keyed by hand on the biped, relative to the standing pose. -->
<gesture-clip version="1" name="beat" function="emphasis-beat" type="beat" base="poses/standing.xml" intensity="0.6"
              description="a short down stroke of the right hand on the stressed word">
  <phases ready="0.3" strokeStart="0.32" stroke="0.42" strokeEnd="0.5" relax="0.6"/>
  <key time="0"/>
  <key time="0.3">
    <joint name="upperarm_right" rotate="-22 0 -8"/>
    <joint name="forearm_right" rotate="-70 -40 0"/>
    <joint name="hand_right" rotate="-10 0 0"/>
  </key>
  <key time="0.42">
    <joint name="upperarm_right" rotate="-18 0 -8"/>
    <joint name="forearm_right" rotate="-45 -40 0"/>
    <joint name="hand_right" rotate="10 0 0"/>
  </key>
  <key time="0.55">
    <joint name="upperarm_right" rotate="-18 0 -8"/>
    <joint name="forearm_right" rotate="-48 -40 0"/>
    <joint name="hand_right" rotate="5 0 0"/>
  </key>
  <key time="1.0"/>
</gesture-clip>
