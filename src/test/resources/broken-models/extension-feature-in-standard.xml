<taskModel about="urn:broken:test" xmlns="http://ce.org/cea-2018">
  <task id="A">
    <input name="x"/>
    <binding slot="$this.external" value="false"/>
  </task>
</taskModel>
