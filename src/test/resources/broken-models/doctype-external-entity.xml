<?xml version="1.0"?>
<!DOCTYPE taskModel [ <!ENTITY secret SYSTEM "file:///etc/passwd"> ]>
<taskModel about="urn:broken:test" xmlns="http://ce.org/cea-2018">
  <task id="A"><precondition>"&secret;"</precondition></task>
</taskModel>
