<?xml version="1.0"?>
<!DOCTYPE taskModel [
  <!ENTITY lol "lol">
  <!ENTITY lol2 "&lol;&lol;&lol;&lol;&lol;&lol;&lol;&lol;&lol;&lol;">
  <!ENTITY lol3 "&lol2;&lol2;&lol2;&lol2;&lol2;&lol2;&lol2;&lol2;&lol2;&lol2;">
  <!ENTITY lol4 "&lol3;&lol3;&lol3;&lol3;&lol3;&lol3;&lol3;&lol3;&lol3;&lol3;">
]>
<taskModel about="urn:broken:test" xmlns="http://ce.org/cea-2018">
  <task id="A"><precondition>"&lol4;"</precondition></task>
</taskModel>
