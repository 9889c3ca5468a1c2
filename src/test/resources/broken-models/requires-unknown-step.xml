<taskModel about="urn:broken:test" xmlns="http://ce.org/cea-2018">
  <task id="A">
    <subtasks id="a1" ordered="false">
      <step name="p" task="B"/>
      <step name="q" task="B" requires="p missing"/>
    </subtasks>
  </task>
  <task id="B"/>
</taskModel>
