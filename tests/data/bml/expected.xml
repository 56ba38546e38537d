<?xml version="1.0" encoding="UTF-8"?>
<!-- What test_bml expects of each file here: where each behaviour lands (a point of it at a
     word's start or end, at an absolute time, or relative to another behaviour's point, plus an
     offset; within a frame), or that a warning names it. Every behaviour with an id in a file
     must be covered by one or the other. -->
<expectations>
  <file name="asap_timing.bml">
    <speech id="s1" start="1.5"/>
    <lands id="gesture1" point="stroke" word="show" offset="-0.25"/>
    <lands id="head1" point="start" time="0.448"/>
    <lands id="head1" point="end" time="1.2"/>
    <lands id="face1" point="start" word="something"/>
    <lands id="face1" point="ready" word="something" offset="0.2"/>
    <lands id="face1" point="relax" word="nice" edge="end"/>
    <lands id="face1" point="end" word="nice" edge="end" offset="0.3"/>
    <lands id="face2" point="start" of="gesture1:stroke" offset="0.3"/>
    <lands id="gaze1" point="start" word="I"/>
    <lands id="gaze1" point="end" word="nice" edge="end"/>
    <lands id="head2" point="start" of="gesture1:end"/>
    <lands id="head2" point="end" of="gesture1:end" offset="0.9"/>
    <lands id="gesture2" point="stroke" word="something" offset="0.1"/>
    <warns id="gesture2" text="only its stroke is placed exactly"/>
    <warns id="head3" text="no behaviour 'speech1'"/>
  </file>
  <file name="greta_lexemes.bml">
    <lands id="h1" point="start" word="there"/>
    <lands id="h1" point="end" word="are"/>
    <lands id="h2" point="start" word="are"/>
    <lands id="h3" point="start" time="2.5"/>
    <lands id="h3" point="end" time="3.2"/>
    <warns id="h4" text="names no side"/>
    <lands id="h4" point="start" time="0.2"/>
    <warns id="h5" text="SPIN"/>
    <lands id="f1" point="start" word="Hello"/>
    <lands id="f1" point="end" word="today" edge="end"/>
    <lands id="g1" point="stroke" word="there"/>
    <warns id="g2" text="IntensifierBeat"/>
    <warns id="f2" text="Furious"/>
    <warns id="s1" text="voice"/>
    <speech id="s1" start="0"/>
  </file>
  <file name="smartbody_act.xml">
    <speech id="sp1" start="0"/>
    <lands id="gz1" point="start" word="Welcome"/>
    <lands id="gz1" point="end" word="store" edge="end"/>
    <lands id="nod1" point="start" word="store"/>
    <lands id="gs1" point="stroke" word="to"/>
    <warns id="gz1" text="participant"/>
    <warns element="lips" text="not realised"/>
    <warns element="event" text="not realised"/>
  </file>
  <file name="constraints.xml">
    <speech id="s1" start="0"/>
    <lands id="g1" point="stroke" word="morning"/>
    <lands id="h1" point="start" word="morning" offset="0.1"/>
    <lands id="z1" point="start" word="you" edge="end"/>
    <lands id="s2" point="start" of="first:end"/>
    <dropped id="g2"/>
    <lands id="f1" point="start" word="Let"/>
    <lands id="f1" point="end" of="first:end" offset="0.8"/>
    <lands id="i1" point="start" of="first:end" offset="0.8"/>
    <lands id="h2" point="start" of="first:end" offset="0.8"/>
  </file>
  <file name="mindmakers_pre10.bml">
    <speech id="speech1" start="0"/>
    <lands id="head1" point="start" word="how"/>
    <lands id="gesture1" point="stroke" word="works"/>
    <lands id="gaze1" point="start" word="This"/>
  </file>
  <file name="unrealised.bml">
    <warns id="s1" text="description"/>
    <warns id="p1" text="not realised"/>
    <warns id="l1" text="not realised"/>
    <warns id="ff1" text="side"/>
    <warns id="gz1" text="door"/>
    <warns id="gz2" text="eyes only"/>
    <lands id="gz2" point="start" time="0.2"/>
    <warns id="g1" text="mode"/>
    <lands id="g1" point="stroke" word="walk"/>
    <warns id="g2" text="p1"/>
    <warns id="h1" text="block 'other'"/>
    <warns id="f1" text="one side"/>
  </file>
  <error name="conflict.bml" text="the timing constraints conflict"/>
  <error name="out_of_order.bml" text="g1:stroke (1.000 s) before g1:start"/>
</expectations>
