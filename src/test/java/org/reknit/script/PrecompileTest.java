package org.reknit.script;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;

/** {@link GraalScriptRuntime#precompile}: the same functions as compile() makes one by one, and nothing run early. */
class PrecompileTest {
    private GraalScriptRuntime js;

    @BeforeEach
    void open() {
        js = new GraalScriptRuntime(ScriptPolicy.sandboxed());
        js.runGlobal("var world = { a: true, b: false }; var ran = false;", "init");
    }

    @AfterEach
    void close() {
        js.close();
    }

    private static ScriptRequest expr(String source, String origin) {
        return new ScriptRequest(source, ScriptMode.EXPRESSION, List.of("$this"), origin);
    }

    private Truth condition(String source, String origin) {
        return js.condition(js.compile(source, ScriptMode.EXPRESSION, List.of("$this"), origin), js.newObject());
    }

    @Test
    void precompiledScriptsAreFoundByCompileAndAnswerAsBefore() {
        js.precompile(List.of(expr("world.a", "m.xml:1: a"), expr("world.b", "m.xml:2: b"), expr("world.a", "m.xml:3: again"),
                new ScriptRequest("$this.x = 1;", ScriptMode.PROGRAM, List.of("$this"), "m.xml:4: grounding")));
        int afterBatch = js.compilations();
        assertEquals(3, afterBatch, "one function per distinct source");
        assertEquals(Truth.TRUE, condition("world.a", "m.xml:1: a"));
        assertEquals(Truth.FALSE, condition("world.b", "m.xml:2: b"));
        Object self = js.newObject();
        js.call(js.compile("$this.x = 1;", ScriptMode.PROGRAM, List.of("$this"), "m.xml:4: grounding"), self);
        assertEquals(1.0, js.toJava(js.get(self, "x")));
        assertEquals(afterBatch, js.compilations(), "compile() found every one done");
    }

    @Test
    void anErrorInAPrecompiledScriptNamesTheUsersLine() {
        String program = "var a = 1;\nnull.x;";
        js.precompile(List.of(expr("world.a", "first"),
                new ScriptRequest(program, ScriptMode.PROGRAM, List.of(), "grounding"), expr("world.b", "last")));
        ScriptFailure f = assertThrows(ScriptFailure.class,
                () -> js.call(js.compile(program, ScriptMode.PROGRAM, List.of(), "grounding")));
        assertTrue(f.getMessage().startsWith("TypeError: "), f.getMessage());
        assertTrue(f.getMessage().endsWith("(line 2)"), f.getMessage());
    }

    @Test
    void aScriptWithASyntaxErrorIsLeftForCompileToReport() {
        js.precompile(List.of(expr("world.a", "good"), expr("a b", "bad"), expr("world.b", "good too"),
                expr("!world.b", "good three")));
        assertEquals(3, js.compilations(), "the others still come from the batch");
        assertEquals(Truth.TRUE, condition("world.a", "good"));
        assertEquals(3, js.compilations(), "found, not compiled again");
        ScriptFailure g = assertThrows(ScriptFailure.class, () -> condition("a b", "bad"));
        assertEquals(ScriptFailure.Reason.SYNTAX, g.reason());
        assertTrue(g.getMessage().startsWith("line 1: Expected"), g.getMessage());
    }

    @Test
    void aBodyThatClosesItsWrapperDoesNotRunWhenPrecompiled() {
        String escape = "1) }); ran = true; ((function(){ (1";
        js.precompile(List.of(expr("world.a", "good"), expr(escape, "escape")));
        assertEquals(Truth.FALSE, js.condition(js.compile("ran", ScriptMode.EXPRESSION, List.of(), "check")));
        ScriptFailure f = assertThrows(ScriptFailure.class, () -> condition(escape, "escape"));
        assertEquals(ScriptFailure.Reason.SYNTAX, f.reason());
        assertEquals(Truth.FALSE, js.condition(js.compile("ran", ScriptMode.EXPRESSION, List.of(), "check")));
    }

    @Test
    void aTemplateOpenedInOneBodyCannotTurnAnothersTextIntoCodeThatRuns() {
        // B alone is a template literal: it parses. Between A's and C's backticks, B's template text would be
        // code in the batch, at the top level of the array, run when the batch is evaluated.
        String a = "0 + `";
        String b = "`)}), ran = true, (function(){ (0 + `";
        String c = "`";
        js.precompile(List.of(expr(a, "a"), expr(b, "b"), expr(c, "c")));
        assertEquals(Truth.FALSE, js.condition(js.compile("ran", ScriptMode.EXPRESSION, List.of(), "check")));
        assertEquals(Truth.FALSE, condition("ran === true", "check again"));
    }

    @Test
    void bodiesWithTemplatesOrBlockCommentsAreCompiledAlone() {
        js.precompile(List.of(expr("1 + `", "open"), expr("`", "close"), expr("world.a /* a */", "commented"),
                expr("`${world.a}` == 'true'", "template"), expr("world.a", "good")));
        assertEquals(1, js.compilations(), "only the plain body went into the batch");
        assertThrows(ScriptFailure.class, () -> condition("1 + `", "open"));
        assertEquals(Truth.TRUE, condition("world.a /* a */", "commented"));
        assertEquals(Truth.TRUE, condition("`${world.a}` == 'true'", "template"));
        assertEquals(Truth.TRUE, condition("world.a", "good"));
    }
}
