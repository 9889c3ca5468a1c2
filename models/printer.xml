<?xml version="1.0" encoding="UTF-8"?>
<!-- A postcondition breakdown of a primitive: Print runs (its JavaScript precondition only asks that the
     printer is on) but the paper has run out, so nothing is printed and its postcondition is false. The
     symbolic twin of its precondition knows the hidden requirement, paper(printer1): the plan
     loadPaper(printer1), print(doc1) replaces what is left of Print, which is then judged again. -->
<taskModel about="urn:reknit:examples:printer"
           xmlns="http://ce.org/cea-2018"
           xmlns:s="urn:reknit:symbolic:1">

  <script init="true">
    function Printer() { this.on = true; this.paper = 10; }
    function Doc(name) { this.name = name; this.printed = false; this.filed = false; }
    var world = { printer1: new Printer(), doc1: new Doc("doc1") };
  </script>

  <s:world>
    <s:object name="printer1" type="Printer" value="world.printer1"/>
    <s:object name="doc1" type="Doc" value="world.doc1"/>
    <s:fluent atom="on(P:Printer)" probe="P.on"/>
    <s:fluent atom="paper(P:Printer)" probe="P.paper &gt; 0"/>
    <s:fluent atom="printed(D:Doc)" probe="D.printed"/>
  </s:world>

  <task id="Publish">
    <input name="doc" type="Doc"/>
    <input name="printer" type="Printer"/>
    <subtasks id="publish">
      <step name="print" task="Print"/>
      <step name="file" task="File"/>
      <binding slot="$print.doc" value="$this.doc"/>
      <binding slot="$print.printer" value="$this.printer"/>
      <binding slot="$file.doc" value="$this.doc"/>
    </subtasks>
  </task>

  <task id="Print">
    <input name="doc" type="Doc"/>
    <input name="printer" type="Printer"/>
    <precondition s:strips="on(?printer), paper(?printer)">$this.printer.on</precondition>
    <postcondition s:strips="printed(?doc)">$this.doc.printed</postcondition>
    <script>if ($this.printer.paper &gt; 0) { $this.printer.paper--; $this.doc.printed = true; }</script>
  </task>

  <task id="LoadPaper">
    <input name="printer" type="Printer"/>
    <precondition s:strips="not paper(?printer)">$this.printer.paper === 0</precondition>
    <postcondition s:strips="paper(?printer)">$this.printer.paper &gt; 0</postcondition>
    <script>$this.printer.paper = 500;</script>
  </task>

  <task id="File">
    <input name="doc" type="Doc"/>
    <precondition s:strips="printed(?doc)">$this.doc.printed</precondition>
    <script>$this.doc.filed = true;</script>
  </task>
</taskModel>
