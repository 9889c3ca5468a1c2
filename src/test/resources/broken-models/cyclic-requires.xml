<taskModel about="urn:broken:test" xmlns="http://ce.org/cea-2018">
  <task id="A">
    <subtasks id="a1" ordered="false">
      <step name="p" task="B" requires="r"/>
      <step name="q" task="B" requires="p"/>
      <step name="r" task="B" requires="q"/>
    </subtasks>
  </task>
  <task id="B"/>
</taskModel>
