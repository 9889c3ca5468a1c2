<taskModel about="urn:reknit:examples:door" xmlns="http://ce.org/cea-2018"
           xmlns:s="urn:reknit:symbolic:1" xmlns:dc="http://purl.org/dc/elements/1.1">
  <dc:title>A robot carries an item through a door</dc:title>

  <s:world>
    <s:object name="door1" type="Door" value="world.door1"/>
    <s:object name="box" type="Item" value="world.box"/>
    <s:objects type="Room" from="world.rooms"/>
    <s:fluent atom="open(D:Door)" probe="D.open"/>
    <s:fluent atom="locked(D:Door)" probe="D.locked"/>
    <s:fluent atom="holding(I:Item)" probe="world.robot.holding === I"/>
    <s:fluent atom="at(robot, R:Room)" probe="world.robot.room === R"/>
    <s:rules>passable(D) :- open(D), \+ locked(D).</s:rules>
  </s:world>

  <script init="true">
    var world = { door1: { open: false, locked: true }, box: {}, rooms: { room1: {}, room2: {} },
                  robot: { holding: null } };
    world.robot.room = world.rooms.room1;
  </script>

  <task id="Transport">
    <input name="item" type="Item"/>
    <input name="door" type="Door"/>
    <subtasks id="carry">
      <step name="pickup" task="Pickup"/>
      <step name="navigate" task="Navigate"/>
      <step name="putdown" task="Putdown"/>
      <binding slot="$pickup.item" value="$this.item"/>
      <binding slot="$navigate.door" value="$this.door"/>
      <binding slot="$putdown.item" value="$this.item"/>
    </subtasks>
  </task>

  <task id="Navigate">
    <input name="door" type="Door"/>
    <subtasks id="throughDoor">
      <step name="unlock" task="Unlock"/>
      <step name="open" task="Open"/>
      <step name="walk" task="Walkthrough"/>
      <binding slot="$unlock.door" value="$this.door"/>
      <binding slot="$open.door" value="$this.door"/>
      <binding slot="$walk.door" value="$this.door"/>
    </subtasks>
  </task>

  <task id="Pickup">
    <input name="item" type="Item"/>
    <precondition s:strips="not holding(?item)">world.robot.holding !== $this.item</precondition>
    <postcondition s:strips="holding(?item)">world.robot.holding === $this.item</postcondition>
    <script>world.robot.holding = $this.item;</script>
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
    <precondition s:strips="passable(?door), at(robot, room1)">$this.door.open</precondition>
    <postcondition s:strips="at(robot, room2), not at(robot, room1)">world.robot.room === world.rooms.room2</postcondition>
    <script>world.robot.room = world.rooms.room2;</script>
  </task>

  <task id="Putdown">
    <input name="item" type="Item"/>
    <precondition s:strips="holding(?item)">world.robot.holding === $this.item</precondition>
    <postcondition s:strips="not holding(?item)">world.robot.holding !== $this.item</postcondition>
    <script>world.robot.holding = null;</script>
  </task>
</taskModel>
