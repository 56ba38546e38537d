<?xml version="1.0" encoding="UTF-8"?>
<!-- Both hands thrown up and out, then dropped: keyed by hand on the biped, relative to the standing pose. -->
<gesture-clip version="1" name="frustration" function="frustration" type="metaphoric" base="poses/standing.xml" intensity="0.9"
              description="both hands thrown up and out, then dropped">
  <phases ready="0.35" strokeStart="0.4" stroke="0.55" strokeEnd="0.85" relax="1.0"/>
  <key time="0"/>
  <key time="0.35">
    <joint name="upperarm_left" rotate="-30 0 30"/>
    <joint name="upperarm_right" rotate="-30 0 -30"/>
    <joint name="forearm_left" rotate="-60 40 0"/>
    <joint name="forearm_right" rotate="-60 -40 0"/>
  </key>
  <key time="0.55">
    <joint name="upperarm_left" rotate="-40 0 55"/>
    <joint name="upperarm_right" rotate="-40 0 -55"/>
    <joint name="forearm_left" rotate="-75 60 0"/>
    <joint name="forearm_right" rotate="-75 -60 0"/>
    <joint name="hand_left" rotate="20 0 0"/>
    <joint name="hand_right" rotate="20 0 0"/>
    <joint name="head" rotate="-6 0 0"/>
  </key>
  <key time="0.85">
    <joint name="upperarm_left" rotate="-38 0 50"/>
    <joint name="upperarm_right" rotate="-38 0 -50"/>
    <joint name="forearm_left" rotate="-70 60 0"/>
    <joint name="forearm_right" rotate="-70 -60 0"/>
    <joint name="head" rotate="-5 0 0"/>
  </key>
  <key time="1.5"/>
</gesture-clip>
