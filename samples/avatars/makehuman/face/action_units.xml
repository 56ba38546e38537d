<?xml version="1.0" encoding="UTF-8"?>
<!-- FACS action units as contractions of the muscles of muscles.xml (0..1) and angles of its
     rotators (degrees). <pair name="x"> sets x_left and x_right. See docs/face-knowledge.md. -->
<action-units version="1">
  <au id="1" name="inner brow raiser"><pair name="frontalis_inner" value="1"/></au>
  <au id="2" name="outer brow raiser">
    <pair name="frontalis_outer" value="1"/><pair name="secondary_frontalis" value="0.7"/>
  </au>
  <au id="4" name="brow lowerer">
    <pair name="lateral_corrugator" value="1"/><pair name="upper_eyelid" value="3"/>
  </au>
  <au id="5" name="upper lid raiser"><pair name="upper_eyelid" value="-8"/></au>
  <au id="6" name="cheek raiser">
    <pair name="zygomatic_minor" value="0.35"/><pair name="upper_eyelid" value="5"/>
  </au>
  <au id="7" name="lid tightener"><pair name="upper_eyelid" value="9"/></au>
  <au id="9" name="nose wrinkler">
    <pair name="levator_labii_alaeque_nasi" value="1"/><pair name="lateral_corrugator" value="0.35"/>
  </au>
  <au id="10" name="upper lip raiser"><pair name="levator_labii_superioris" value="1"/></au>
  <au id="12" name="lip corner puller"><pair name="zygomatic_major" value="1"/></au>
  <au id="14" name="dimpler"><pair name="risorius" value="0.5"/><channel name="orbicularis_oris" value="0.1"/></au>
  <au id="15" name="lip corner depressor"><pair name="depressor_anguli_oris" value="1"/></au>
  <au id="16" name="lower lip depressor">
    <pair name="depressor_labii_inferioris" value="1"/><channel name="jaw" value="2"/>
  </au>
  <au id="17" name="chin raiser"><pair name="mentalis" value="1"/></au>
  <au id="18" name="lip pucker"><channel name="orbicularis_oris" value="1"/></au>
  <au id="20" name="lip stretcher"><pair name="risorius" value="1"/></au>
  <au id="22" name="lip funneler"><channel name="orbicularis_oris" value="0.7"/><channel name="jaw" value="4"/></au>
  <au id="23" name="lip tightener"><channel name="orbicularis_oris" value="0.45"/></au>
  <au id="24" name="lip pressor">
    <channel name="orbicularis_oris" value="0.3"/><pair name="mentalis" value="0.4"/><channel name="jaw" value="-1"/>
  </au>
  <au id="25" name="lips part">
    <channel name="jaw" value="4"/><pair name="depressor_labii_inferioris" value="0.4"/>
  </au>
  <au id="26" name="jaw drop"><channel name="jaw" value="13"/></au>
  <au id="27" name="mouth stretch"><channel name="jaw" value="24"/><pair name="risorius" value="0.2"/></au>
  <au id="41" name="lid droop"><pair name="upper_eyelid" value="12"/></au>
  <au id="43" name="eyes closed"><pair name="upper_eyelid" value="30"/></au>
  <au id="45" name="blink"><pair name="upper_eyelid" value="30"/></au>
</action-units>
