<taskModel about="urn:broken:test" xmlns="http://ce.org/cea-2018">
  <task id="A">
    <subtasks id="a1">
      <step name="first" task="abc:B"/>
    </subtasks>
  </task>
</taskModel>
