<taskModel about="urn:broken:test" xmlns="http://example.org/tasks">
  <task id="A"/>
</taskModel>
