<?xml version="1.0" encoding="UTF-8"?>
<!-- The standard pipeline, as Pipeline::standard builds it. Copy this file, insert your own
     filter stages (registered by a plugin) between these, and name it in the config flag of avatara say or schedule. Stages
     before "compile" see the performance tree (docs/script.md); "compile" makes the schedule. -->
<pipeline version="1">
  <stage name="parse"/>
  <stage name="recommend"/>
  <stage name="tts"/>
  <stage name="lipsync"/>
  <stage name="compile"/>
</pipeline>
