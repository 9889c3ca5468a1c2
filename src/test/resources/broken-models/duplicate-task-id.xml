<taskModel about="urn:broken:test" xmlns="http://www.cs.wpi.edu/~rich/cetask/cea-2018-ext">
  <task id="A"/>
  <task id="B"/>
  <task id="A"/>
</taskModel>
