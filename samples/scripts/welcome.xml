<?xml version="1.0" encoding="UTF-8"?>
<!-- A script in Avatara's own format (docs/script.md): sentences with their language,
     emphasis, pauses, expressions over words, gestures by communicative function, head
     movements and gaze. Untagged words get behaviours from the language's rules. -->
<script version="1" lang="en">
  <sentence>
    <gesture function="greeting"/>Hello, and <expression name="joy" intensity="0.6">welcome to the help desk.</expression>
  </sentence>
  <sentence>
    I can show you <emphasis>exactly</emphasis> where the forms are. <pause ms="300"/>
    <head action="nod"/>Shall we start?
  </sentence>
  <sentence lang="zh">
    ni3 hao3, <expression name="smile" intensity="0.8">huan1 ying2</expression>.
  </sentence>
</script>
