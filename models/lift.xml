<?xml version="1.0" encoding="UTF-8"?>
<!-- Repair for an ancestor's goal: the lift breaks down, and the broken step (TakeLift) has only a
     JavaScript precondition, so there is nothing to plan for at the step itself. The nearest condition with
     a symbolic twin is the parent's postcondition, at(robot, lab): the plan (two walks by the stairs)
     replaces what is left of Reach, and TakeLift and RideLift are superseded. -->
<taskModel about="urn:reknit:examples:lift"
           xmlns="http://ce.org/cea-2018"
           xmlns:s="urn:reknit:symbolic:1">

  <script init="true">
    function Room(name) { this.name = name; }
    var world = {
      rooms: { hall: new Room("hall"), stairs: new Room("stairs"), lab: new Room("lab") },
      lift: { working: true },
      robot: { room: null, inLift: false },
      log: []
    };
    world.robot.room = world.rooms.hall;
    world.links = [["hall", "stairs"], ["stairs", "lab"]];
    world.linked = function (a, b) {
      return world.links.some(function (l) {
        return (world.rooms[l[0]] === a &amp;&amp; world.rooms[l[1]] === b) ||
               (world.rooms[l[1]] === a &amp;&amp; world.rooms[l[0]] === b);
      });
    };
  </script>

  <s:world>
    <s:objects type="Room" from="world.rooms"/>
    <s:fluent atom="at(robot, R:Room)" probe="world.robot.room === R"/>
    <s:fluent atom="link(A:Room, B:Room)" probe="world.linked(A, B)"/>
  </s:world>

  <task id="Visit">
    <subtasks id="visit">
      <step name="prepare" task="Prepare"/>
      <step name="reach" task="Reach"/>
      <step name="report" task="Report"/>
    </subtasks>
  </task>

  <task id="Prepare">
    <script>world.log.push("prepared");</script>
  </task>

  <!-- The only symbolic condition on the way: where Reach must end. -->
  <task id="Reach">
    <postcondition s:strips="at(robot, lab)">world.robot.room === world.rooms.lab</postcondition>
    <subtasks id="byLift">
      <step name="takeLift" task="TakeLift"/>
      <step name="rideLift" task="RideLift"/>
    </subtasks>
  </task>

  <task id="TakeLift">
    <precondition>world.lift.working</precondition>
    <script>world.robot.inLift = true;</script>
  </task>

  <task id="RideLift">
    <script>world.robot.room = world.rooms.lab; world.robot.inLift = false;</script>
  </task>

  <task id="Report">
    <precondition s:strips="at(robot, lab)">world.robot.room === world.rooms.lab</precondition>
    <script>world.log.push("reported from " + world.robot.room.name);</script>
  </task>

  <!-- Not a step of any recipe: an operator for the planner only. -->
  <task id="Walk">
    <input name="from" type="Room"/>
    <input name="to" type="Room"/>
    <precondition s:strips="at(robot, ?from), link(?from, ?to)">
      world.robot.room === $this.from &amp;&amp; world.linked($this.from, $this.to)
    </precondition>
    <postcondition s:strips="at(robot, ?to), not at(robot, ?from)">world.robot.room === $this.to</postcondition>
    <script>world.robot.room = $this.to;</script>
  </task>
</taskModel>
