<?xml version="1.0" encoding="UTF-8"?>
<!-- The door example of the paper "Plan repair in reactive HTNs using symbolic planning" (Figures 1-4):
     a robot carries an item through a locked door. Each procedural condition has a symbolic twin (s:strips),
     and <s:world> says how the symbolic state is read off the JavaScript world. -->
<taskModel about="urn:reknit:examples:door"
           xmlns="http://ce.org/cea-2018"
           xmlns:s="urn:reknit:symbolic:1"
           xmlns:dc="http://purl.org/dc/elements/1.1/">
  <dc:title>Transport through a locked door</dc:title>

  <script init="true">
    function Door(open, locked) { this.open = open; this.locked = locked; }
    function Item(name) { this.name = name; this.room = null; }
    function Room(name) { this.name = name; }
    var world = {
      rooms: { room1: new Room("room1"), room2: new Room("room2") },
      door1: new Door(false, true),
      box: new Item("box"),
      robot: { room: null, holding: null }
    };
    world.robot.room = world.rooms.room1;
    world.box.room = world.rooms.room1;
  </script>

  <s:world>
    <s:object name="door1" type="Door" value="world.door1"/>
    <s:object name="box" type="Item" value="world.box"/>
    <s:objects type="Room" from="world.rooms"/>
    <s:fluent atom="open(D:Door)" probe="D.open"/>
    <s:fluent atom="locked(D:Door)" probe="D.locked"/>
    <s:fluent atom="holding(I:Item)" probe="world.robot.holding === I"/>
    <s:fluent atom="handempty" probe="world.robot.holding === null"/>
    <s:fluent atom="at(robot, R:Room)" probe="world.robot.room === R"/>
  </s:world>

  <task id="Transport">
    <input name="item" type="Item"/>
    <input name="door" type="Door"/>
    <postcondition s:strips="at(robot, room2), handempty">
      world.robot.room === world.rooms.room2 &amp;&amp; world.robot.holding === null
    </postcondition>
    <subtasks id="transport">
      <step name="pickup" task="Pickup"/>
      <step name="navigate" task="Navigate"/>
      <step name="putdown" task="Putdown"/>
      <binding slot="$pickup.item" value="$this.item"/>
      <binding slot="$navigate.door" value="$this.door"/>
      <binding slot="$putdown.item" value="$this.item"/>
    </subtasks>
  </task>

  <task id="Pickup">
    <input name="item" type="Item"/>
    <precondition s:strips="handempty">world.robot.holding === null &amp;&amp; $this.item.room === world.robot.room</precondition>
    <postcondition s:strips="holding(?item), not handempty">world.robot.holding === $this.item</postcondition>
    <script>world.robot.holding = $this.item; $this.item.room = null;</script>
  </task>

  <task id="Navigate">
    <input name="door" type="Door"/>
    <postcondition s:strips="at(robot, room2)">world.robot.room === world.rooms.room2</postcondition>
    <subtasks id="navigate">
      <step name="unlock" task="Unlock"/>
      <step name="open" task="Open"/>
      <step name="walkthrough" task="Walkthrough"/>
      <binding slot="$unlock.door" value="$this.door"/>
      <binding slot="$open.door" value="$this.door"/>
      <binding slot="$walkthrough.door" value="$this.door"/>
    </subtasks>
  </task>

  <task id="Unlock">
    <input name="door" type="Door"/>
    <precondition s:strips="locked(?door)">$this.door.locked</precondition>
    <postcondition s:strips="not locked(?door)">!$this.door.locked</postcondition>
    <script>$this.door.locked = false;</script>
  </task>

  <task id="Open">
    <input name="door" type="Door"/>
    <precondition s:strips="not locked(?door), not open(?door)">!$this.door.locked &amp;&amp; !$this.door.open</precondition>
    <postcondition s:strips="open(?door)">$this.door.open</postcondition>
    <script>$this.door.open = true;</script>
  </task>

  <task id="Walkthrough">
    <input name="door" type="Door"/>
    <precondition s:strips="open(?door)">$this.door.open</precondition>
    <postcondition s:strips="at(robot, room2), not at(robot, room1)">world.robot.room === world.rooms.room2</postcondition>
    <script>world.robot.room = world.rooms.room2;</script>
  </task>

  <task id="Putdown">
    <input name="item" type="Item"/>
    <precondition s:strips="holding(?item)">world.robot.holding === $this.item</precondition>
    <postcondition s:strips="handempty, not holding(?item)">world.robot.holding === null</postcondition>
    <script>$this.item.room = world.robot.room; world.robot.holding = null;</script>
  </task>
</taskModel>
