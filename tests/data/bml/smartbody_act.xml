<?xml version="1.0" encoding="UTF-8"?>
<!-- In the style of NVBG's output for SmartBody: an <act> around the block, speech with marks
     named after it straight in <speech>, lip-sync tracks and SmartBody events. -->
<act>
  <participant id="brad" role="actor"/>
  <bml>
    <speech id="sp1" ref="voice_defaultTTS" type="application/ssml+xml">
      <mark name="sp1:T0"/>Welcome
      <mark name="sp1:T1"/>to
      <mark name="sp1:T2"/>our
      <mark name="sp1:T3"/>store.
      <mark name="sp1:T4"/>
    </speech>
    <gaze participant="brad" id="gz1" target="user" start="sp1:T0" end="sp1:T4" priority="5"/>
    <head id="nod1" type="NOD" amount="0.4" start="sp1:T3" priority="5"/>
    <gesture id="gs1" lexeme="WAVE" stroke="sp1:T1"/>
    <lips viseme="Ah" articulation="1.0" start="0.2" ready="0.25" relax="0.3" end="0.4"/>
    <sbm:event xmlns:sbm="http://ict.usc.edu" message="sbm chr brad prune"/>
  </bml>
</act>
