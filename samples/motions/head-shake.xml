<?xml version="1.0" encoding="UTF-8"?>
<!-- The head turns side to side three times: keyed by hand on the biped, relative to the standing pose. -->
<gesture-clip version="1" name="head-shake" function="negation" type="emblem" base="poses/standing.xml" intensity="0.6"
              description="the head turns side to side three times">
  <phases ready="0.1" strokeStart="0.15" stroke="0.25" strokeEnd="0.95" relax="1.05"/>
  <key time="0"/>
  <key time="0.25">
    <joint name="head" rotate="0 16 0"/>
    <joint name="neck" rotate="0 6 0"/>
  </key>
  <key time="0.5">
    <joint name="head" rotate="0 -16 0"/>
    <joint name="neck" rotate="0 -6 0"/>
  </key>
  <key time="0.75">
    <joint name="head" rotate="0 14 0"/>
    <joint name="neck" rotate="0 5 0"/>
  </key>
  <key time="0.95">
    <joint name="head" rotate="0 -8 0"/>
    <joint name="neck" rotate="0 -3 0"/>
  </key>
  <key time="1.25"/>
</gesture-clip>
