<taskModel about="urn:broken:test" xmlns="http://www.cs.wpi.edu/~rich/cetask/cea-2018-ext"
           xmlns:disco="urn:disco.wpi.edu:Disco">
  <task id="Greet">
    <subtasks id="greet1">
      <step name="hello" task="disco:Say"/>
    </subtasks>
  </task>
</taskModel>
