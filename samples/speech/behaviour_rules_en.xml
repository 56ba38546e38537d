<?xml version="1.0" encoding="UTF-8"?>
<!-- Behaviour recommendation for English (BEAT-style): behaviours attached to words the script
     did not tag. A word already carrying a behaviour of the same type is left alone. Greetings
     and short answers count at the start of a sentence only; a negation in a tag question
     ("..., doesn't it?") asks for agreement and is not shaken. Measured on
     tests/data/behaviour/en.tsv (docs/script.md). -->
<behaviour-rules version="1" language="en">
  <rule words="hello hi hey welcome greetings" phrases="good morning|good afternoon|good evening|nice to meet you"
        at="start" behaviour="gesture" function="greeting"/>
  <rule words="goodbye bye farewell" behaviour="gesture" function="farewell"/>
  <rule phrases="see you|good night|take care" at="start" behaviour="gesture" function="farewell"/>
  <rule words="no not never nothing nobody none nowhere neither nor don't can't won't isn't aren't doesn't didn't wasn't weren't
               haven't hasn't hadn't shouldn't couldn't wouldn't mustn't cannot"
        in-tag-question="false" behaviour="head" action="shake"/>
  <rule words="yes yeah yep exactly indeed agreed absolutely certainly" phrases="of course" behaviour="head" action="nod"/>
  <rule words="sure okay ok right alright correct true" at="start" behaviour="head" action="nod"/>
  <rule words="you your yours" behaviour="gesture" function="point-addressee"/>
  <rule words="i me my mine myself" behaviour="gesture" function="point-self"/>
  <rule words="here this these" behaviour="gesture" function="offer"/>
  <rule words="first second third finally" behaviour="gesture" function="enumeration"/>
  <rule words="maybe perhaps possibly" behaviour="gesture" function="uncertainty-shrug"/>
  <rule words="stop wait" behaviour="gesture" function="stop"/>
  <rule emphasis="true" behaviour="gesture" function="emphasis-beat"/>
  <rule emphasis="true" behaviour="expression" name="interest" intensity="0.8"/>
  <rule question="true" behaviour="expression" name="interest" intensity="0.7"/>
</behaviour-rules>
