<?xml version="1.0" encoding="UTF-8"?>
<!-- Two blocks in an <act>: the first with a constraint block, the second appended after it
     and a third interrupting the second (ASAP's bmla:interrupt). -->
<act xmlns:bmla="http://www.asap-project.org/bmla">
  <bml xmlns="http://www.bml-initiative.org/bml/bml-1.0" id="first">
    <speech id="s1"><text>Good <sync id="w1"/>morning to <sync id="w2"/>you.</text></speech>
    <gesture id="g1" lexeme="BEAT"/>
    <head id="h1" lexeme="NOD"/>
    <gaze id="z1" target="left"/>
    <constraint id="c1">
      <synchronize ref="s1:w1">
        <sync ref="g1:stroke"/>
        <sync ref="h1:start-0.1"/>
      </synchronize>
      <after ref="s1:end">
        <sync ref="z1:start"/>
      </after>
    </constraint>
  </bml>
  <bml xmlns="http://www.bml-initiative.org/bml/bml-1.0" id="second" composition="APPEND">
    <speech id="s2"><text>Let me show you around the shop.</text></speech>
    <gesture id="g2" lexeme="offer" stroke="s2:end"/>
    <faceLexeme id="f1" lexeme="joy" start="s2:start" end="s2:end"/>
  </bml>
  <bml xmlns="http://www.bml-initiative.org/bml/bml-1.0" id="third" bmla:appendAfter="first">
    <bmla:interrupt id="i1" target="second" start="0.8"/>
    <head id="h2" lexeme="SHAKE" start="i1:start" end="i1:start+0.7"/>
  </bml>
</act>
