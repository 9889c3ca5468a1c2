<taskModel about="urn:broken:test" xmlns="http://ce.org/cea-2018">
  <task id="A">
    <subtasks id="a1">
      <step name="b" task="B"/>
      <step name="b" task="B"/>
    </subtasks>
  </task>
  <task id="B"/>
</taskModel>
