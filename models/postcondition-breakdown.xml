<?xml version="1.0" encoding="UTF-8"?>
<!-- A postcondition breakdown: BoilWater's script only heats the kettle when there is power, and its
     procedural precondition does not check the power (the hidden requirement its symbolic twin states).
     When the breaker trips just before BoilWater, the script runs, the kettle stays cold and the
     postcondition is false. A repair can reset the breaker and boil again: resetBreaker, boilWater(kettle1). -->
<taskModel about="urn:reknit:examples:tea"
           xmlns="http://ce.org/cea-2018"
           xmlns:s="urn:reknit:symbolic:1"
           xmlns:dc="http://purl.org/dc/elements/1.1/">
  <dc:title>Make tea when the breaker may trip</dc:title>

  <script init="true">
    function Kettle(name) { this.name = name; this.full = false; this.hot = false; }
    var world = {
      kettle1: new Kettle("kettle1"),
      power: { on: true },
      cup: { tea: false }
    };
  </script>

  <s:world>
    <s:object name="kettle1" type="Kettle" value="world.kettle1"/>
    <s:fluent atom="full(K:Kettle)" probe="K.full"/>
    <s:fluent atom="hot(K:Kettle)" probe="K.hot"/>
    <s:fluent atom="powered" probe="world.power.on"/>
    <s:fluent atom="tea" probe="world.cup.tea"/>
  </s:world>

  <task id="MakeTea">
    <input name="kettle" type="Kettle"/>
    <postcondition s:strips="tea">world.cup.tea</postcondition>
    <subtasks id="makeTea">
      <step name="fill" task="FillKettle"/>
      <step name="boil" task="BoilWater"/>
      <step name="pour" task="PourTea"/>
      <binding slot="$fill.kettle" value="$this.kettle"/>
      <binding slot="$boil.kettle" value="$this.kettle"/>
      <binding slot="$pour.kettle" value="$this.kettle"/>
    </subtasks>
  </task>

  <task id="FillKettle">
    <input name="kettle" type="Kettle"/>
    <precondition s:strips="not full(?kettle)">!$this.kettle.full</precondition>
    <postcondition s:strips="full(?kettle)">$this.kettle.full</postcondition>
    <script>$this.kettle.full = true;</script>
  </task>

  <task id="BoilWater">
    <input name="kettle" type="Kettle"/>
    <precondition s:strips="full(?kettle), powered">$this.kettle.full</precondition>
    <postcondition s:strips="hot(?kettle)">$this.kettle.hot</postcondition>
    <script>if (world.power.on) $this.kettle.hot = true;</script>
  </task>

  <task id="PourTea">
    <input name="kettle" type="Kettle"/>
    <precondition s:strips="full(?kettle), hot(?kettle)">$this.kettle.full &amp;&amp; $this.kettle.hot</precondition>
    <postcondition s:strips="tea, not full(?kettle)">world.cup.tea &amp;&amp; !$this.kettle.full</postcondition>
    <script>world.cup.tea = true; $this.kettle.full = false;</script>
  </task>

  <!-- In no recipe: only a repair plan uses it. -->
  <task id="ResetBreaker">
    <precondition s:strips="not powered">!world.power.on</precondition>
    <postcondition s:strips="powered">world.power.on</postcondition>
    <script>world.power.on = true;</script>
  </task>
</taskModel>
