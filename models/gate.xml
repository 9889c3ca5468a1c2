<?xml version="1.0" encoding="UTF-8"?>
<!-- A goal that needs derived predicates: Pass requires safe(?gate), which no task sets. The rules say a
     gate is safe when it is clear and not alarmed, and clear when it is open and not locked. A storm
     shuts, locks and alarms the gate; the planner works back through the rules to disarm, unlock, open. -->
<taskModel about="urn:reknit:examples:gate"
           xmlns="http://ce.org/cea-2018"
           xmlns:s="urn:reknit:symbolic:1">

  <script init="true">
    function Gate() { this.open = true; this.locked = false; this.alarmed = false; }
    var world = { gate1: new Gate(), robot: { outside: false, ready: false } };
  </script>

  <s:world>
    <s:object name="gate1" type="Gate" value="world.gate1"/>
    <s:fluent atom="open(G:Gate)" probe="G.open"/>
    <s:fluent atom="locked(G:Gate)" probe="G.locked"/>
    <s:fluent atom="alarmed(G:Gate)" probe="G.alarmed"/>
    <s:fluent atom="outside" probe="world.robot.outside"/>
    <s:rules>
      clear(G) :- open(G), \+ locked(G).
      safe(G) :- clear(G), \+ alarmed(G).
    </s:rules>
  </s:world>

  <task id="Leave">
    <input name="gate" type="Gate"/>
    <postcondition s:strips="outside">world.robot.outside</postcondition>
    <subtasks id="leave">
      <step name="approach" task="Approach"/>
      <step name="pass" task="Pass"/>
      <binding slot="$pass.gate" value="$this.gate"/>
    </subtasks>
  </task>

  <task id="Approach">
    <script>world.robot.ready = true;</script>
  </task>

  <task id="Pass">
    <input name="gate" type="Gate"/>
    <precondition s:strips="safe(?gate)">$this.gate.open &amp;&amp; !$this.gate.locked &amp;&amp; !$this.gate.alarmed</precondition>
    <postcondition s:strips="outside">world.robot.outside</postcondition>
    <script>world.robot.outside = true;</script>
  </task>

  <task id="Disarm">
    <input name="gate" type="Gate"/>
    <precondition s:strips="alarmed(?gate)">$this.gate.alarmed</precondition>
    <postcondition s:strips="not alarmed(?gate)">!$this.gate.alarmed</postcondition>
    <script>$this.gate.alarmed = false;</script>
  </task>

  <task id="Unlock">
    <input name="gate" type="Gate"/>
    <precondition s:strips="locked(?gate), not alarmed(?gate)">$this.gate.locked &amp;&amp; !$this.gate.alarmed</precondition>
    <postcondition s:strips="not locked(?gate)">!$this.gate.locked</postcondition>
    <script>$this.gate.locked = false;</script>
  </task>

  <task id="Open">
    <input name="gate" type="Gate"/>
    <precondition s:strips="not locked(?gate), not open(?gate)">!$this.gate.locked &amp;&amp; !$this.gate.open</precondition>
    <postcondition s:strips="open(?gate)">$this.gate.open</postcondition>
    <script>$this.gate.open = true;</script>
  </task>
</taskModel>
