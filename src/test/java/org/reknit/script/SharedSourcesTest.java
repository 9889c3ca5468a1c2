package org.reknit.script;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import org.junit.jupiter.api.Test;

/**
 * Texts that recur across runtimes get one JVM-wide source ({@link SharedSources}); each runtime still has its
 * own functions, its own world and its own origins in messages.
 */
class SharedSourcesTest {
    @Test
    void aTextGetsItsSharedSourceAtItsSecondSighting() {
        CheckedBodies.Key key = new CheckedBodies.Key(false, ScriptMode.EXPRESSION, List.of("$this"),
                "world.sharedSourcesTest_" + System.nanoTime());
        assertNull(SharedSources.sources(List.of(key), k -> ScriptCompiler.wrap(k.source(), k.mode(), k.parameters()))[0], "new to the JVM: left to the batch");
        var second = SharedSources.sources(List.of(key), k -> ScriptCompiler.wrap(k.source(), k.mode(), k.parameters()))[0];
        assertNotNull(second);
        assertTrue(second.getName().startsWith(SharedSources.NAME_PREFIX), second.getName());
        assertSame(second, SharedSources.sources(List.of(key), k -> ScriptCompiler.wrap(k.source(), k.mode(), k.parameters()))[0], "one source for the JVM");
    }

    @Test
    void runtimesSharingSourcesKeepTheirOwnWorldsAndOrigins() {
        String program = "world.n = (world.n || 0) + 1;\nif (world.n > 1) null.x;";
        String unique = "world.shared_" + System.nanoTime();
        for (int round = 0; round < 3; round++) {
            try (GraalScriptRuntime js = new GraalScriptRuntime(ScriptPolicy.sandboxed())) {
                js.runGlobal("var world = { a: " + (round % 2 == 0) + " };", "init");
                String origin = "m" + round + ".xml:7: grounding";
                js.precompile(List.of(
                        new ScriptRequest(program, ScriptMode.PROGRAM, List.of(), origin),
                        new ScriptRequest(unique + " === undefined && world.a", ScriptMode.EXPRESSION, List.of(), "cond")));
                int compiled = js.compilations();
                assertEquals(2, compiled, "round " + round);
                CompiledScript grounding = js.compile(program, ScriptMode.PROGRAM, List.of(), origin);
                js.call(grounding);
                ScriptFailure f = assertThrows(ScriptFailure.class, () -> js.call(grounding),
                        "round " + round + ": the world of an earlier runtime is not this one's");
                assertTrue(f.getMessage().endsWith("(line 2)"), () -> "the user's own line: " + f.getMessage());
                assertEquals(origin, f.origin(), "this runtime's origin");
                Truth expected = round % 2 == 0 ? Truth.TRUE : Truth.FALSE;
                assertEquals(expected, js.condition(js.compile(unique + " === undefined && world.a",
                        ScriptMode.EXPRESSION, List.of(), "cond")), "round " + round);
                assertEquals(compiled, js.compilations(), "compile() found the precompiled functions");
            }
        }
    }
}
