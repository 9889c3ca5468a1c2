<?xml version="1.0" encoding="UTF-8"?>
<!-- An ordinary CEA-2018 model, without any symbolic markup: its breakdowns cannot be repaired, and the
     run must say why. The same errand as the door, in JavaScript only. -->
<taskModel about="urn:reknit:examples:plain"
           xmlns="http://ce.org/cea-2018">

  <script init="true">
    var world = { door: { open: false, locked: true }, inside: false };
  </script>

  <task id="Enter">
    <subtasks id="enter">
      <step name="unlock" task="Unlock"/>
      <step name="open" task="Open"/>
      <step name="walkIn" task="WalkIn"/>
    </subtasks>
  </task>

  <task id="Unlock">
    <precondition>world.door.locked</precondition>
    <postcondition>!world.door.locked</postcondition>
    <script>world.door.locked = false;</script>
  </task>

  <task id="Open">
    <precondition>!world.door.locked &amp;&amp; !world.door.open</precondition>
    <postcondition>world.door.open</postcondition>
    <script>world.door.open = true;</script>
  </task>

  <task id="WalkIn">
    <precondition>world.door.open</precondition>
    <postcondition>world.inside</postcondition>
    <script>world.inside = true;</script>
  </task>
</taskModel>
