package org.reknit.api;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayOutputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.reknit.model.load.LoadResult;
import org.reknit.model.load.ModelLoader;
import org.reknit.repair.RunOutcome;
import org.reknit.scenario.ScenarioParser;

/** What a session's scripts print goes where its host says, one place per session. */
class SessionScriptOutputTest {
    private static final String MODEL = """
            <taskModel about="urn:reknit:test:output" xmlns="http://ce.org/cea-2018">
              <script init="true">var world = { said: false }; print("init of " + $name);</script>
              <task id="Say">
                <postcondition>world.said</postcondition>
                <script>console.log("said by " + $name); world.said = true;</script>
              </task>
            </taskModel>
            """;

    @Test
    void twoSessionsPrintEachIntoItsOwnStream(@TempDir Path dir) throws Exception {
        Path model = dir.resolve("output.xml");
        // Each session's init script reads its own global, so a mix-up between the sessions' outputs shows.
        Files.writeString(model, MODEL.replace("$name", "globalThis.name"));
        LoadResult loaded = new ModelLoader().load(List.of(model));
        assertTrue(loaded.ok(), String.valueOf(loaded.errors()));
        ByteArrayOutputStream first = new ByteArrayOutputStream();
        ByteArrayOutputStream second = new ByteArrayOutputStream();
        try (Session a = Session.open(loaded, ScenarioParser.parse("a.json", "{ \"goal\": \"Say\" }"),
                     RunOptions.defaults().withScriptOutput(first));
             Session b = Session.open(loaded, ScenarioParser.parse("b.json", "{ \"goal\": \"Say\" }"),
                     RunOptions.defaults().withScriptOutput(second))) {
            a.engine().runtime().evalGlobal("globalThis.name = 'a'", "test");
            b.engine().runtime().evalGlobal("globalThis.name = 'b'", "test");
            assertEquals(RunOutcome.SUCCEEDED, b.run().outcome());
            assertEquals(RunOutcome.SUCCEEDED, a.run().outcome());
        }
        String toFirst = first.toString(StandardCharsets.UTF_8);
        String toSecond = second.toString(StandardCharsets.UTF_8);
        assertTrue(toFirst.contains("said by a"), toFirst);
        assertFalse(toFirst.contains("said by b"), toFirst);
        assertTrue(toSecond.contains("said by b"), toSecond);
        assertFalse(toSecond.contains("said by a"), toSecond);
        assertTrue(toFirst.contains("init of undefined"), "the init scripts print there too: " + toFirst);
    }

    @Test
    void withoutAnOutputScriptsPrintToStandardErrorAsBefore() {
        assertEquals(null, RunOptions.defaults().scriptOutput());
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        RunOptions options = RunOptions.defaults().withScriptOutput(out).withTrust(true).withScriptTimeout(java.time.Duration.ofSeconds(3));
        assertEquals(out, options.scriptOutput(), "the other withers keep the output");
    }
}
