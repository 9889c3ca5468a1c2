<taskModel about="urn:broken:test" xmlns="http://ce.org/cea-2018">
  <task id="A">
    <input name="x" type="number"/>
    <colour name="red"/>
  </task>
</taskModel>
