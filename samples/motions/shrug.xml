<?xml version="1.0" encoding="UTF-8"?>
<!-- Shoulders up, forearms out, palms up: keyed by hand on the biped, relative to the standing pose. -->
<gesture-clip version="1" name="shrug" function="uncertainty-shrug" type="emblem" base="poses/standing.xml" intensity="0.7"
              description="shoulders up, forearms out, palms up">
  <phases ready="0.35" strokeStart="0.4" stroke="0.55" strokeEnd="0.9" relax="1.05"/>
  <key time="0"/>
  <key time="0.35">
    <joint name="clavicle_left" rotate="0 0 8"/>
    <joint name="clavicle_right" rotate="0 0 -8"/>
    <joint name="upperarm_left" rotate="0 0 10"/>
    <joint name="upperarm_right" rotate="0 0 -10"/>
    <joint name="forearm_left" rotate="-60 60 0"/>
    <joint name="forearm_right" rotate="-60 -60 0"/>
  </key>
  <key time="0.55">
    <joint name="clavicle_left" rotate="0 0 14"/>
    <joint name="clavicle_right" rotate="0 0 -14"/>
    <joint name="upperarm_left" rotate="-5 0 18"/>
    <joint name="upperarm_right" rotate="-5 0 -18"/>
    <joint name="forearm_left" rotate="-70 80 0"/>
    <joint name="forearm_right" rotate="-70 -80 0"/>
    <joint name="head" rotate="0 0 6"/>
  </key>
  <key time="0.9">
    <joint name="clavicle_left" rotate="0 0 12"/>
    <joint name="clavicle_right" rotate="0 0 -12"/>
    <joint name="upperarm_left" rotate="-5 0 16"/>
    <joint name="upperarm_right" rotate="-5 0 -16"/>
    <joint name="forearm_left" rotate="-68 80 0"/>
    <joint name="forearm_right" rotate="-68 -80 0"/>
    <joint name="head" rotate="0 0 5"/>
  </key>
  <key time="1.5"/>
</gesture-clip>
