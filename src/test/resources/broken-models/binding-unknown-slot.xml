<taskModel about="urn:broken:test" xmlns="http://ce.org/cea-2018">
  <task id="A">
    <input name="x" type="number"/>
    <subtasks id="a1">
      <step name="b" task="B"/>
      <binding slot="$b.z" value="$this.x"/>
    </subtasks>
  </task>
  <task id="B">
    <input name="y" type="number"/>
  </task>
</taskModel>
