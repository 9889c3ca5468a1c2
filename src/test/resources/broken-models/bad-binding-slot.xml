<taskModel about="urn:broken:test" xmlns="http://ce.org/cea-2018">
  <task id="A">
    <subtasks id="a1">
      <step name="b" task="B"/>
      <binding slot="b.y" value="1"/>
    </subtasks>
  </task>
  <task id="B">
    <input name="y" type="number"/>
  </task>
</taskModel>
