<?xml version="1.0" encoding="UTF-8"?>
<!-- A dialogue model with repair: a robot delivers a parcel into an office for a person who holds the key.
     The office door is locked, so Enter's precondition is false when the robot gets there: a breakdown.
     The repair's plan is unlock(door), open(door); Unlock is the person's (its external is true: the Guide
     asks them to do it; its script simulates their act in the model's world, and errand.properties says so
     with Unlock@simulated, so the person's done runs it) and Open the robot's (the Guide proposes to do
     it). See docs/INTERACTION.md and models/errand.console (the golden transcript). -->
<taskModel about="urn:reknit:examples:errand"
           xmlns="http://www.cs.wpi.edu/~rich/cetask/cea-2018-ext"
           xmlns:s="urn:reknit:symbolic:1">

  <script init="true">
    function Door(name) { this.name = name; this.open = false; this.locked = true; }
    Door.prototype.toString = function () { return this.name; };
    var world = { door: new Door("the office door"), robot: { inside: false, carrying: false } };
  </script>

  <s:world>
    <s:object name="door" type="Door" value="world.door"/>
    <s:fluent atom="open(D:Door)" probe="D.open"/>
    <s:fluent atom="locked(D:Door)" probe="D.locked"/>
  </s:world>

  <task id="Deliver">
    <input name="door" type="Door"/>
    <subtasks id="delivering">
      <step name="fetch" task="Fetch"/>
      <step name="enter" task="Enter"/>
      <step name="drop" task="Drop"/>
      <binding slot="$enter.door" value="$this.door"/>
    </subtasks>
  </task>

  <task id="Fetch">
    <script>world.robot.carrying = true;</script>
  </task>

  <task id="Enter">
    <input name="door" type="Door"/>
    <precondition s:strips="open(?door)">$this.door.open</precondition>
    <script>world.robot.inside = true;</script>
  </task>

  <task id="Drop">
    <script>world.robot.carrying = false;</script>
  </task>

  <!-- The person's: external is true, so the Guide never offers to do it; the script is what their act
       does to the model's world (Unlock@simulated in errand.properties). -->
  <task id="Unlock">
    <input name="door" type="Door"/>
    <precondition s:strips="locked(?door)">$this.door.locked</precondition>
    <postcondition s:strips="not locked(?door)">!$this.door.locked</postcondition>
    <binding slot="$this.external" value="true"/>
    <script>$this.door.locked = false;</script>
  </task>

  <task id="Open">
    <input name="door" type="Door"/>
    <precondition s:strips="not locked(?door), not open(?door)">!$this.door.locked &amp;&amp; !$this.door.open</precondition>
    <postcondition s:strips="open(?door)">$this.door.open</postcondition>
    <script>$this.door.open = true;</script>
  </task>
</taskModel>
