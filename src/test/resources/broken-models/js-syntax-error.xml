<taskModel about="urn:broken:test" xmlns="http://ce.org/cea-2018">
  <task id="A">
    <precondition>world.door.open &amp;&amp;</precondition>
    <script>if (x { y(); }</script>
  </task>
</taskModel>
