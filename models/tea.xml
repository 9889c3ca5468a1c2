<?xml version="1.0" encoding="UTF-8"?>
<!-- An applicability breakdown: Boil can use the kettle or the stove, and neither recipe applies (the
     kettle was unplugged, the stove has no gas). The applicability of the kettle recipe has a symbolic
     twin, plugged(kettle1); the plan plugIn(kettle1) is spliced before Boil, which then chooses again and
     takes byKettle. -->
<taskModel about="urn:reknit:examples:tea"
           xmlns="http://ce.org/cea-2018"
           xmlns:s="urn:reknit:symbolic:1">

  <script init="true">
    function Kettle() { this.plugged = true; this.hot = false; }
    function Stove() { this.gas = false; }
    var world = { kettle1: new Kettle(), stove1: new Stove(), water: { hot: false }, cup: { full: false } };
  </script>

  <s:world>
    <s:object name="kettle1" type="Kettle" value="world.kettle1"/>
    <s:object name="stove1" type="Stove" value="world.stove1"/>
    <s:fluent atom="plugged(K:Kettle)" probe="K.plugged"/>
    <s:fluent atom="gas(S:Stove)" probe="S.gas"/>
    <s:fluent atom="hotWater" probe="world.water.hot"/>
  </s:world>

  <task id="MakeTea">
    <subtasks id="makeTea">
      <step name="boil" task="Boil"/>
      <step name="pour" task="Pour"/>
    </subtasks>
  </task>

  <task id="Boil">
    <postcondition s:strips="hotWater">world.water.hot</postcondition>
    <subtasks id="byKettle">
      <step name="switchOn" task="SwitchOn"/>
      <applicable s:strips="plugged(kettle1)">world.kettle1.plugged</applicable>
    </subtasks>
    <subtasks id="byStove">
      <step name="light" task="Light"/>
      <applicable s:strips="gas(stove1)">world.stove1.gas</applicable>
    </subtasks>
  </task>

  <!-- Only JavaScript: the way the water gets hot is not something the planner may do on its own. -->
  <task id="SwitchOn">
    <precondition>world.kettle1.plugged</precondition>
    <script>world.water.hot = true;</script>
  </task>

  <task id="Light">
    <precondition>world.stove1.gas</precondition>
    <script>world.water.hot = true;</script>
  </task>

  <task id="Pour">
    <precondition s:strips="hotWater">world.water.hot</precondition>
    <script>world.cup.full = true;</script>
  </task>

  <task id="PlugIn">
    <input name="kettle" type="Kettle"/>
    <precondition s:strips="not plugged(?kettle)">!$this.kettle.plugged</precondition>
    <postcondition s:strips="plugged(?kettle)">$this.kettle.plugged</postcondition>
    <script>$this.kettle.plugged = true;</script>
  </task>
</taskModel>
