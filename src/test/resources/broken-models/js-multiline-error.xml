<taskModel about="urn:broken:test" xmlns="http://ce.org/cea-2018">
  <script init="true">
    var world = { open: false };
    function toggle() {
      world.open = !world.open
    ]
  </script>
  <task id="A">
    <precondition>world.open</precondition>
  </task>
</taskModel>
