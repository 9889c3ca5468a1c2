<?xml version="1.0" encoding="UTF-8"?>
<!-- An applicability breakdown: Commute has two recipes, by car (needs fuel) and by bus (needs the buses
     running). The buses are on strike from the start; when the tank is drained while the commuter gets
     dressed, neither recipe applies. A repair can make the car recipe applicable again: refuel. -->
<taskModel about="urn:reknit:examples:commute"
           xmlns="http://ce.org/cea-2018"
           xmlns:s="urn:reknit:symbolic:1"
           xmlns:dc="http://purl.org/dc/elements/1.1/">
  <dc:title>Commute when the car may be out of fuel and the buses on strike</dc:title>

  <script init="true">
    var world = {
      me: { at: "home", dressed: false },
      car: { fuel: 1 },
      bus: { running: false }
    };
  </script>

  <s:world>
    <s:fluent atom="dressed" probe="world.me.dressed"/>
    <s:fluent atom="atwork" probe="world.me.at === 'work'"/>
    <s:fluent atom="fueled" probe="world.car.fuel &gt; 0"/>
    <s:fluent atom="busrunning" probe="world.bus.running"/>
  </s:world>

  <task id="GoToWork">
    <postcondition s:strips="atwork, dressed">world.me.at === 'work' &amp;&amp; world.me.dressed</postcondition>
    <subtasks id="goToWork">
      <step name="dress" task="GetDressed"/>
      <step name="commute" task="Commute"/>
    </subtasks>
  </task>

  <task id="GetDressed">
    <postcondition s:strips="dressed">world.me.dressed</postcondition>
    <script>world.me.dressed = true;</script>
  </task>

  <task id="Commute">
    <precondition s:strips="not atwork">world.me.at !== 'work'</precondition>
    <postcondition s:strips="atwork">world.me.at === 'work'</postcondition>
    <subtasks id="byCar">
      <step name="drive" task="Drive"/>
      <applicable s:strips="fueled">world.car.fuel &gt; 0</applicable>
    </subtasks>
    <subtasks id="byBus">
      <step name="ride" task="RideBus"/>
      <applicable s:strips="busrunning">world.bus.running</applicable>
    </subtasks>
  </task>

  <task id="Drive">
    <precondition s:strips="fueled">world.car.fuel &gt; 0</precondition>
    <postcondition s:strips="atwork">world.me.at === 'work'</postcondition>
    <script>world.me.at = 'work'; world.car.fuel = world.car.fuel - 1;</script>
  </task>

  <task id="RideBus">
    <precondition s:strips="busrunning">world.bus.running</precondition>
    <postcondition s:strips="atwork">world.me.at === 'work'</postcondition>
    <script>world.me.at = 'work';</script>
  </task>

  <!-- In no recipe: only a repair plan uses it. -->
  <task id="Refuel">
    <precondition s:strips="not fueled">!(world.car.fuel &gt; 0)</precondition>
    <postcondition s:strips="fueled">world.car.fuel &gt; 0</postcondition>
    <script>world.car.fuel = 5;</script>
  </task>
</taskModel>
