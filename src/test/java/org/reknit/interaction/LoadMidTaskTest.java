package org.reknit.interaction;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertInstanceOf;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import java.util.Map;

import org.junit.jupiter.api.Test;
import org.reknit.engine.Node;
import org.reknit.model.load.ModelLoader;

/** CETask's {@code load} in a running session: the new model joins, the tree, the focus and the global scope stay. */
class LoadMidTaskTest {
    private static final String FIRST = """
            <taskModel about="urn:test:first" xmlns="http://www.cs.wpi.edu/~rich/cetask/cea-2018-ext">
              <script init="true">var counter = 41;</script>
              <task id="Errand">
                <subtasks id="errand"><step name="go" task="Go"/><step name="pay" task="Pay"/></subtasks>
              </task>
              <task id="Go"><script>counter++;</script></task>
              <task id="Pay"><script>counter++;</script></task>
            </taskModel>
            """;
    private static final String SECOND = """
            <taskModel about="urn:test:second" xmlns="http://www.cs.wpi.edu/~rich/cetask/cea-2018-ext">
              <script init="true">var greeting = 'hello';</script>
              <task id="Greet"><script>counter = counter + 100;</script></task>
            </taskModel>
            """;

    @Test
    void aModelLoadedMidTaskJoinsTheRunningTree() {
        ModelLoader loader = new ModelLoader();
        try (Interaction i = Interaction.open(loader.loadString("first.xml", FIRST), InteractionOptions.sandboxed())) {
            Node errand = i.task("Errand", Map.of()).task();
            i.yes(); // Go
            i.load(loader.loadStrings(List.of(Map.entry("first.xml", FIRST), Map.entry("second.xml", SECOND))));
            assertSame(errand, i.tops().get(0), "the tree stays");
            assertEquals(42.0, ((Number) i.runtime().toJava(i.eval("counter"))).doubleValue(), "the global scope stays");
            assertEquals("hello", i.runtime().toJava(i.eval("greeting")), "the new model's init script ran");
            assertInstanceOf(Reply.Advice.ProposeExecute.class, i.next().advice().orElseThrow(), "Pay is still proposed");
            Node greet = i.task("Greet", Map.of()).task();
            assertEquals(2, i.tops().size());
            assertTrue(i.tops().contains(greet));
            assertThrows(InteractionException.class, () -> i.load(loader.loadString("second.xml", SECOND)),
                    "the current models must come first");
        }
    }
}
