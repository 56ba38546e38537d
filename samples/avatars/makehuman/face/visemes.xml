<?xml version="1.0" encoding="UTF-8"?>
<!-- The 20 visemes of the paper's Table 1: 8 for Mandarin initials, 11 for finals, 1 neutral,
     shared by English phonemes. Each is a pose of action units (intensities) and channels
     (contractions, jaw degrees). `oculus` names the Oculus/Meta viseme used for export. -->
<visemes version="1">
  <viseme id="1" name="b p m" mandarin="b p m" english="b p m" oculus="PP">
    <au id="24" intensity="0.7"/><au id="23" intensity="0.3"/>
  </viseme>
  <viseme id="2" name="f" mandarin="f" english="f v" oculus="FF">
    <au id="10" intensity="0.3"/><channel name="upper_lip" value="-5"/><channel name="lower_lip" value="-20"/><channel name="jaw" value="1"/>
  </viseme>
  <viseme id="3" name="d t n" mandarin="d t n" english="d t n" oculus="DD">
    <au id="25" intensity="0.5"/><channel name="upper_lip" value="-2"/><channel name="tongue_tip" value="-30"/>
  </viseme>
  <viseme id="4" name="l" mandarin="l" english="l" oculus="nn">
    <au id="25" intensity="0.7"/><channel name="upper_lip" value="-2"/><channel name="tongue_tip" value="-40"/>
  </viseme>
  <viseme id="5" name="g k h" mandarin="g k h" english="h k g ng" oculus="kk">
    <au id="25" intensity="0.8"/><channel name="upper_lip" value="-1"/>
  </viseme>
  <viseme id="6" name="j q x" mandarin="j q x" english="th dh" oculus="TH">
    <au id="25" intensity="0.5"/><au id="20" intensity="0.35"/><channel name="upper_lip" value="-2"/>
  </viseme>
  <viseme id="7" name="zh ch sh r" mandarin="zh ch sh r" english="zh ch sh r" oculus="CH">
    <au id="22" intensity="0.8"/><au id="25" intensity="0.2"/>
  </viseme>
  <viseme id="8" name="z c s" mandarin="z c s" english="z s" oculus="SS">
    <au id="20" intensity="0.5"/><au id="25" intensity="0.25"/><channel name="upper_lip" value="-3"/>
  </viseme>
  <viseme id="9" name="a" mandarin="a ang" english="aa" oculus="aa">
    <au id="25" intensity="1"/><au id="26" intensity="0.1"/><channel name="upper_lip" value="-3"/>
  </viseme>
  <viseme id="10" name="ai" mandarin="ai an" english="ey" oculus="E">
    <au id="25" intensity="1"/><au id="26" intensity="0.05"/><au id="20" intensity="0.45"/><channel name="upper_lip" value="-3"/>
  </viseme>
  <viseme id="11" name="ao" mandarin="ao" english="ao aw oy ay" oculus="aa">
    <au id="25" intensity="1"/><au id="26" intensity="0.1"/><au id="22" intensity="0.4"/>
  </viseme>
  <viseme id="12" name="o" mandarin="o" english="uh" oculus="O">
    <au id="25" intensity="0.9"/><au id="18" intensity="0.6"/><au id="22" intensity="0.3"/>
  </viseme>
  <viseme id="13" name="ou" mandarin="ou" english="ow" oculus="U">
    <au id="25" intensity="0.8"/><au id="18" intensity="0.9"/>
  </viseme>
  <viseme id="14" name="e" mandarin="e eng" english="eh" oculus="E">
    <au id="25" intensity="1"/><au id="20" intensity="0.25"/><channel name="upper_lip" value="-2"/>
  </viseme>
  <viseme id="15" name="ei" mandarin="ei en" english="ae ax ah" oculus="aa">
    <au id="25" intensity="0.9"/><au id="20" intensity="0.3"/><channel name="upper_lip" value="-2"/>
  </viseme>
  <viseme id="16" name="er" mandarin="er" english="er" oculus="RR">
    <au id="25" intensity="0.45"/><au id="22" intensity="0.5"/>
  </viseme>
  <viseme id="17" name="i" mandarin="i" english="y iy ih ix" oculus="I">
    <au id="25" intensity="0.6"/><au id="20" intensity="0.9"/><au id="12" intensity="0.25"/><channel name="upper_lip" value="-3"/>
  </viseme>
  <viseme id="18" name="u" mandarin="u" english="w uw" oculus="U">
    <au id="25" intensity="0.4"/><au id="18" intensity="1"/>
  </viseme>
  <viseme id="19" name="ü" mandarin="ü (v)" english="jh" oculus="U">
    <au id="25" intensity="0.4"/><au id="18" intensity="0.8"/><au id="20" intensity="0.15"/>
  </viseme>
  <viseme id="20" name="neutral" mandarin="silence" english="silence" oculus="sil"/>
</visemes>
