<?xml version="1.0" encoding="UTF-8"?>
<!-- A plan whose arguments the planner chooses: the robot carries a parcel from the mail room to the
     office, and is carried off to the cellar on the way. Drop needs at(robot, ?place); the planner finds
     the route among five rooms, choosing ?from and ?to of each goto. -->
<taskModel about="urn:reknit:examples:rooms"
           xmlns="http://ce.org/cea-2018"
           xmlns:s="urn:reknit:symbolic:1">

  <script init="true">
    function Room(name) { this.name = name; }
    function Parcel(name) { this.name = name; }
    var world = { rooms: {}, robot: { room: null, holding: null }, parcel: new Parcel("parcel") };
    ["mail", "hall", "office", "cellar", "garden"].forEach(function (n) { world.rooms[n] = new Room(n); });
    // doors between rooms, both ways
    world.doors = [["mail", "hall"], ["hall", "office"], ["hall", "cellar"], ["cellar", "garden"], ["garden", "office"],
                   ["mail", "office"]];
    world.adjacent = function (a, b) {
      return world.doors.some(function (d) {
        return (world.rooms[d[0]] === a &amp;&amp; world.rooms[d[1]] === b) ||
               (world.rooms[d[1]] === a &amp;&amp; world.rooms[d[0]] === b);
      });
    };
    world.robot.room = world.rooms.mail;
    world.parcel.room = world.rooms.mail;
  </script>

  <s:world>
    <s:objects type="Room" from="world.rooms"/>
    <s:object name="parcel" type="Parcel" value="world.parcel"/>
    <s:fluent atom="at(robot, R:Room)" probe="world.robot.room === R"/>
    <s:fluent atom="adjacent(A:Room, B:Room)" probe="world.adjacent(A, B)"/>
    <s:fluent atom="holding(P:Parcel)" probe="world.robot.holding === P"/>
  </s:world>

  <task id="Deliver">
    <input name="parcel" type="Parcel"/>
    <input name="place" type="Room"/>
    <subtasks id="deliver">
      <step name="take" task="Take"/>
      <step name="move" task="Goto"/>
      <step name="drop" task="Drop"/>
      <binding slot="$take.parcel" value="$this.parcel"/>
      <binding slot="$move.from" value="world.robot.room"/>
      <binding slot="$move.to" value="$this.place"/>
      <binding slot="$drop.parcel" value="$this.parcel"/>
      <binding slot="$drop.place" value="$this.place"/>
    </subtasks>
  </task>

  <task id="Take">
    <input name="parcel" type="Parcel"/>
    <precondition>world.robot.holding === null &amp;&amp; $this.parcel.room === world.robot.room</precondition>
    <postcondition s:strips="holding(?parcel)">world.robot.holding === $this.parcel</postcondition>
    <script>world.robot.holding = $this.parcel; $this.parcel.room = null;</script>
  </task>

  <task id="Goto">
    <input name="from" type="Room"/>
    <input name="to" type="Room"/>
    <precondition s:strips="at(robot, ?from), adjacent(?from, ?to)">
      world.robot.room === $this.from &amp;&amp; world.adjacent($this.from, $this.to)
    </precondition>
    <postcondition s:strips="at(robot, ?to), not at(robot, ?from)">world.robot.room === $this.to</postcondition>
    <script>world.robot.room = $this.to;</script>
  </task>

  <task id="Drop">
    <input name="parcel" type="Parcel"/>
    <input name="place" type="Room"/>
    <precondition s:strips="at(robot, ?place), holding(?parcel)">
      world.robot.room === $this.place &amp;&amp; world.robot.holding === $this.parcel
    </precondition>
    <postcondition s:strips="not holding(?parcel)">world.robot.holding === null &amp;&amp; $this.parcel.room === $this.place</postcondition>
    <script>$this.parcel.room = world.robot.room; world.robot.holding = null;</script>
  </task>
</taskModel>
