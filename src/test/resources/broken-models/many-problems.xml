<taskModel about="urn:broken:test" xmlns="http://ce.org/cea-2018">
  <task id="A">
    <input name="model" type="string"/>
    <subtasks id="a1">
      <step name="b" task="Missing"/>
      <step name="b" task="B"/>
      <binding slot="$zz.y" value="1"/>
    </subtasks>
  </task>
  <task id="B"/>
</taskModel>
