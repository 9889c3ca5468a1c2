<taskModel xmlns="http://ce.org/cea-2018">
  <task id="A"/>
</taskModel>
