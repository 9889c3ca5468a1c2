package org.reknit.model.load;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.AbstractMap;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.reknit.model.Binding;
import org.reknit.model.Condition;
import org.reknit.model.Literal;
import org.reknit.model.Recipe;
import org.reknit.model.Script;
import org.reknit.model.Step;
import org.reknit.model.TaskClass;
import org.reknit.model.TaskModel;
import org.reknit.model.TaskRef;
import org.reknit.model.Term;
import org.reknit.model.World;

class ModelLoaderTest {
    private static final String DOOR = """
            <taskModel about="urn:test:door" xmlns="http://ce.org/cea-2018"
                       xmlns:s="urn:reknit:symbolic:1" xmlns:dc="http://purl.org/dc/elements/1.1">
              <dc:title>Door</dc:title>
              <s:world>
                <s:object name="door1" type="Door" value="world.door1"/>
                <s:objects type="Room" from="world.rooms"/>
                <s:fluent atom="open(D:Door)" probe="D.open"/>
                <s:fluent atom="locked(D:Door)" probe="D.locked"/>
                <s:fluent atom="at(robot, R:Room)" probe="world.robot.room === R"/>
                <s:rules>passable(D) :- open(D), \\+ locked(D).
                  blocked(D) :- locked(D).</s:rules>
              </s:world>
              <task id="Navigate">
                <input name="door" type="Door"/>
                <subtasks id="viaDoor">
                  <step name="u" task="Unlock"/>
                  <step name="w" task="Walk" minOccurs="0" maxOccurs="unbounded"/>
                  <step name="r" task="Walk" minOccurs="2"/>
                  <applicable s:strips="not open(?door)">true</applicable>
                  <binding slot="$u.door" value="$this.door"/>
                </subtasks>
              </task>
              <task id="Unlock">
                <input name="door" type="Door" modified="out"/>
                <output name="out" type="Door"/>
                <precondition s:strips="locked(?door), at(robot, Room)">world.door1.locked</precondition>
                <postcondition sufficient="true" s:strips="not locked(?door)">!world.door1.locked</postcondition>
                <script platform="p" deviceType="d">world.door1.locked = false;</script>
              </task>
              <task id="Walk"/>
              <subtasks id="unordered" goal="Navigate" ordered="false">
                <step name="a" task="Walk"/>
                <step name="b" task="Walk" requires="a"/>
              </subtasks>
              <script task="Walk Unlock">var x = 1;</script>
              <script init="true">var world = {};</script>
            </taskModel>
            """;

    private TaskModel door() {
        LoadResult r = new ModelLoader().loadString("door.xml", DOOR);
        assertTrue(r.ok(), () -> r.diagnostics().toString());
        return r.models().get(0);
    }

    @Test
    void readsTasksSlotsAndConditions() {
        TaskModel m = door();
        assertEquals("urn:test:door", m.about());
        assertEquals("Door", m.metadata().get("title"));
        TaskClass unlock = m.task("Unlock");
        assertEquals("door", unlock.inputs().get(0).name());
        assertEquals("out", unlock.inputs().get(0).modified());
        assertEquals("Door", unlock.outputs().get(0).type());
        assertTrue(unlock.postcondition().sufficient());
        assertFalse(unlock.precondition().sufficient());
        assertEquals("world.door1.locked", unlock.precondition().script());
        assertEquals(Condition.Kind.POSTCONDITION, unlock.postcondition().kind());
        Script s = unlock.scripts().get(0);
        assertEquals("p", s.platform());
        assertEquals("d", s.deviceType());
        assertEquals(23, unlock.location().line());
    }

    @Test
    void readsStepsWithOccurrenceDefaults() {
        Recipe r = door().task("Navigate").nestedRecipes().get(0);
        assertEquals(new TaskRef("urn:test:door", "Navigate"), r.goal());
        assertTrue(r.ordered());
        Step u = r.step("u");
        assertEquals(1, u.minOccurs());
        assertEquals(1, u.maxOccurs());
        assertEquals(Step.UNBOUNDED, r.step("w").maxOccurs());
        assertEquals(0, r.step("w").minOccurs());
        assertEquals(2, r.step("r").maxOccurs());
        Binding b = r.bindings().get(0);
        assertEquals("u", b.target());
        assertEquals("door", b.targetSlot());
        assertEquals("$this.door", b.value());
        assertNotNull(r.applicable().symbolic());
        assertFalse(r.applicable().symbolic().literals().get(0).positive());
    }

    @Test
    void readsTopLevelRecipesAndScripts() {
        TaskModel m = door();
        Recipe top = m.recipes().get(0);
        assertEquals(new TaskRef("urn:test:door", "Navigate"), top.goal());
        assertFalse(top.ordered());
        assertEquals(List.of("a"), top.step("b").requires());
        assertEquals(2, m.scripts().get(0).tasks().size());
        assertEquals(1, m.initScripts().size());
        assertTrue(m.initScripts().get(0).init());
    }

    @Test
    void parsesSymbolicConditions() {
        Condition pre = door().task("Unlock").precondition();
        List<Literal> lits = pre.symbolic().literals();
        assertEquals(2, lits.size());
        assertEquals(new Term.TaskSlot("door"), lits.get(0).atom().args().get(0));
        assertEquals(new Term.Constant("robot"), lits.get(1).atom().args().get(0));
        assertEquals(new Term.Variable("Room", null), lits.get(1).atom().args().get(1));
        assertEquals("locked(?door), at(robot, Room)", pre.symbolic().toString());
    }

    @Test
    void readsTheWorld() {
        World w = door().world();
        assertEquals("door1", w.objects().get(0).name());
        assertEquals("Room", w.objectGroups().get(0).type());
        assertEquals(3, w.fluents().size());
        assertEquals(new Term.Variable("R", "Room"), w.fluents().get(2).pattern().args().get(1));
        assertEquals(List.of("passable/1", "blocked/1"), w.derived());
        assertTrue(w.rules().contains("passable(D)"));
    }

    @Test
    void modelWithoutSymbolicMarkupHasNoWorld() {
        LoadResult r = new ModelLoader().loadString("plain.xml",
                "<taskModel about=\"urn:x\" xmlns=\"http://ce.org/cea-2018\"><task id=\"A\"/></taskModel>");
        assertTrue(r.ok(), () -> r.diagnostics().toString());
        assertNull(r.models().get(0).world());
    }

    @Test
    void referencesResolveAcrossModelsLoadedTogether() {
        String base = "<taskModel about=\"urn:base\" xmlns=\"http://ce.org/cea-2018\"><task id=\"B\"/></taskModel>";
        String user = """
                <taskModel about="urn:user" xmlns="http://ce.org/cea-2018" xmlns:b="urn:base">
                  <task id="A"><subtasks id="a1"><step name="s" task="b:B"/></subtasks></task>
                  <subtasks id="extra" goal="b:B"><step name="t" task="A"/></subtasks>
                </taskModel>""";
        LoadResult r = new ModelLoader().loadStrings(List.of(
                new AbstractMap.SimpleEntry<>("base.xml", base), new AbstractMap.SimpleEntry<>("user.xml", user)));
        assertTrue(r.ok(), () -> r.diagnostics().toString());
        TaskRef b = new TaskRef("urn:base", "B");
        assertEquals(b, r.models().get(1).task("A").nestedRecipes().get(0).step("s").task());
        assertEquals(1, r.modelSet().recipesFor(b).size());
        assertNotNull(r.modelSet().task(b));
    }

    @Test
    void extensionNamespaceRelaxations() {
        String ext = """
                <taskModel about="urn:ext" xmlns="http://www.cs.wpi.edu/~rich/cetask/cea-2018-ext">
                  <task id="edu.x.Say$Agent">
                    <input name="text"/>
                    <binding slot="$this.external" value="false"/>
                  </task>
                  <task id="Top"><subtasks id="t"><step name="any"/></subtasks></task>
                </taskModel>""";
        LoadResult r = new ModelLoader().loadString("ext.xml", ext);
        assertTrue(r.ok(), () -> r.diagnostics().toString());
        TaskClass say = r.models().get(0).task("edu.x.Say$Agent");
        assertNull(say.inputs().get(0).type());
        assertEquals("this", say.bindings().get(0).target());
        assertEquals("external", say.bindings().get(0).targetSlot());
        assertNull(r.models().get(0).task("Top").nestedRecipes().get(0).step("any").task());
    }
}
