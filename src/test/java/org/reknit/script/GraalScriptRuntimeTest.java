package org.reknit.script;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotSame;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import java.util.Optional;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;

class GraalScriptRuntimeTest {
    private GraalScriptRuntime js;

    @BeforeEach
    void open() {
        js = new GraalScriptRuntime(ScriptPolicy.sandboxed());
    }

    @AfterEach
    void close() {
        js.close();
    }

    private CompiledScript expr(String source, String... params) {
        return js.compile(source, ScriptMode.EXPRESSION, List.of(params), "test.xml: " + source);
    }

    @Test
    void conditionsAreThreeValued() {
        js.runGlobal("var world = { door: { open: true, locked: false } };", "init");
        assertEquals(Truth.TRUE, js.condition(expr("world.door.open && !world.door.locked")));
        assertEquals(Truth.FALSE, js.condition(expr("world.door.locked")));
        assertEquals(Truth.UNKNOWN, js.condition(expr("world.door.unknownField")));
        assertEquals(Truth.UNKNOWN, js.condition(expr("null")));
    }

    @Test
    void aConditionThatIsNotABooleanFails() {
        ScriptFailure f = assertThrows(ScriptFailure.class, () -> js.condition(expr("42")));
        assertEquals(ScriptFailure.Reason.NOT_BOOLEAN, f.reason());
        assertEquals("returned 42, not a boolean", f.getMessage());
        assertEquals("test.xml: 42", f.origin());
        ScriptFailure s = assertThrows(ScriptFailure.class, () -> js.condition(expr("'yes'")));
        assertEquals("returned \"yes\", not a boolean", s.getMessage());
        ScriptFailure o = assertThrows(ScriptFailure.class, () -> js.condition(expr("({open: true})")));
        assertEquals("returned {open: true}, not a boolean", o.getMessage());
    }

    @Test
    void parametersAreBoundPerCall() {
        CompiledScript c = expr("$this.n > $b.limit", "$this", "$b");
        Object self = js.newObject();
        Object bound = js.newObject();
        js.put(self, "n", 3);
        js.put(bound, "limit", 2);
        assertEquals(Truth.TRUE, js.condition(c, self, bound));
        js.put(bound, "limit", 5);
        assertEquals(Truth.FALSE, js.condition(c, self, bound));
    }

    @Test
    void anExpressionMayEndWithASemicolon() {
        assertEquals(Truth.TRUE, js.condition(expr("1 < 2;")));
    }

    @Test
    void callReturnsAnExpressionsValueAndUndefinedForAProgram() {
        assertEquals(7.0, js.toJava(js.call(expr("3 + 4"))));
        CompiledScript program = js.compile("var local = 1; return 5;", ScriptMode.PROGRAM, List.of(), "p");
        assertTrue(js.isUndefined(js.call(program)));
    }

    @Test
    void theSameSourceIsCompiledOnceAndNeverPerCall() {
        CompiledScript a = expr("1 + 1 == 2");
        int afterFirst = js.compilations();
        CompiledScript b = expr("1 + 1 == 2");
        assertSame(a, b);
        for (int i = 0; i < 100; i++) {
            js.condition(a);
        }
        assertEquals(afterFirst, js.compilations());
        CompiledScript otherOrigin = js.compile("1 + 1 == 2", ScriptMode.EXPRESSION, List.of(), "elsewhere");
        assertNotSame(a, otherOrigin);
        assertEquals("elsewhere", otherOrigin.origin());
        assertEquals(afterFirst, js.compilations(), "a second origin reuses the function");
        expr("1 + 1 == 3");
        assertEquals(afterFirst + 1, js.compilations());
    }

    @Test
    void aSyntaxErrorNamesTheUsersLine() {
        ScriptFailure f = assertThrows(ScriptFailure.class,
                () -> js.compile("x = 1;\ny = ;\n", ScriptMode.PROGRAM, List.of(), "model.xml: Init"));
        assertEquals(ScriptFailure.Reason.SYNTAX, f.reason());
        assertTrue(f.getMessage().startsWith("line 2: "), f.getMessage());
        assertEquals("model.xml: Init", f.origin());
        ScriptFailure g = assertThrows(ScriptFailure.class, () -> expr("a b"));
        assertTrue(g.getMessage().startsWith("line 1: Expected"), g.getMessage());
        ScriptFailure unclosed = assertThrows(ScriptFailure.class, () -> expr("(a +\n b"));
        assertTrue(unclosed.getMessage().startsWith("line 2: "), unclosed.getMessage());
        ScriptFailure early = assertThrows(ScriptFailure.class, () -> expr("world.box +"));
        assertEquals("line 1: Expected an operand but the script ends", early.getMessage());
    }

    @Test
    void syntaxErrorParsesWithoutRunning() {
        js.runGlobal("var ran = false;", "init");
        assertEquals(Optional.empty(), js.syntaxError("ran = true", ScriptMode.PROGRAM));
        assertEquals(Truth.FALSE, js.condition(expr("ran")));
        Optional<String> error = js.syntaxError("ok = 1;\nif (", ScriptMode.PROGRAM);
        assertTrue(error.isPresent());
        assertTrue(error.get().startsWith("line 2: "), error.get());
        assertTrue(js.syntaxError("a &&", ScriptMode.EXPRESSION).get().startsWith("line 1: "));
        assertEquals(Optional.empty(), js.syntaxError("a && b;", ScriptMode.EXPRESSION));
    }

    @Test
    void aSourceCannotCloseItsWrapperAndRunAtCompileTime() {
        String expression = "1) }); globalThis.escaped = true; ((function(){ (1";
        ScriptFailure e = assertThrows(ScriptFailure.class, () -> expr(expression));
        assertEquals(ScriptFailure.Reason.SYNTAX, e.reason());
        assertTrue(e.getMessage().startsWith("line 1: "), e.getMessage());
        String program = "x = 1;\n}); globalThis.escaped = true; (function(){";
        ScriptFailure p = assertThrows(ScriptFailure.class,
                () -> js.compile(program, ScriptMode.PROGRAM, List.of(), "p"));
        assertTrue(p.getMessage().startsWith("line 2: "), p.getMessage());
        assertEquals("undefined", js.typeOf(js.evalGlobal("globalThis.escaped", "check")));
        assertTrue(js.syntaxError(expression, ScriptMode.EXPRESSION).isPresent());
        assertTrue(js.syntaxError(program, ScriptMode.PROGRAM).isPresent());
        assertEquals(Truth.TRUE, js.condition(expr("true")));
    }

    @Test
    void aGlobalProgramMayNotReturn() {
        assertEquals(Optional.empty(), js.syntaxError("x = 1;\nreturn 2;", ScriptMode.PROGRAM));
        Optional<String> error = js.globalSyntaxError("x = 1;\nreturn 2;");
        assertTrue(error.isPresent() && error.get().startsWith("line 2: "), error.toString());
        assertEquals(Optional.empty(), js.globalSyntaxError("var y = 1; function f() { return y; }"));
        ScriptFailure f = assertThrows(ScriptFailure.class, () -> js.runGlobal("x = 1;\nreturn 2;", "event"));
        assertEquals(ScriptFailure.Reason.SYNTAX, f.reason());
    }

    @Test
    void aThrowSaysWhatAndWhereAndTheRuntimeGoesOn() {
        CompiledScript c = js.compile("var a = 1;\nnull.x;", ScriptMode.PROGRAM, List.of(), "grounding");
        ScriptFailure f = assertThrows(ScriptFailure.class, () -> js.call(c));
        assertEquals(ScriptFailure.Reason.THREW, f.reason());
        assertTrue(f.getMessage().startsWith("TypeError: "), f.getMessage());
        assertTrue(f.getMessage().endsWith("(line 2)"), f.getMessage());
        ScriptFailure s = assertThrows(ScriptFailure.class, () -> js.runGlobal("throw 'no door'", "event"));
        assertTrue(s.getMessage().startsWith("threw \"no door\""), s.getMessage());
        assertEquals(Truth.TRUE, js.condition(expr("true")));
    }

    @Test
    void initScriptsDefineGlobalsThatLaterScriptsReadAndModify() {
        js.runGlobal("var sum = 0; function add(x) { sum += x; }", "init");
        CompiledScript program = js.compile("sum += $this.output1; add(1);", ScriptMode.PROGRAM, List.of("$this"), "g");
        Object self = js.newObject();
        js.put(self, "output1", 10);
        js.call(program, self);
        js.call(program, self);
        assertEquals(22.0, js.toJava(js.evalGlobal("sum", "check")));
        assertEquals(Truth.TRUE, js.condition(expr("sum == 22")));
    }

    @Test
    void evalGlobalTakesObjectLiterals() {
        Object o = js.evalGlobal("{ open: true, n: 1 }", "input");
        assertEquals("object", js.typeOf(o));
        assertEquals(List.of("open", "n"), js.keys(o));
        assertEquals("{open: true, n: 1}", js.display(o));
    }

    @Test
    void twoRuntimesDoNotShareGlobals() {
        try (GraalScriptRuntime other = new GraalScriptRuntime(ScriptPolicy.sandboxed())) {
            js.runGlobal("var shared = 1;", "init");
            assertEquals("undefined", other.typeOf(other.evalGlobal("typeof shared === 'undefined' ? undefined : shared", "x")));
            other.runGlobal("Object.prototype.polluted = true;", "evil");
            assertEquals(Truth.UNKNOWN, js.condition(expr("({}).polluted")));
            CompiledScript mine = expr("true");
            assertThrows(IllegalArgumentException.class, () -> other.condition(mine));
        }
    }

    @Test
    void identityIsJavaScriptIdentity() {
        js.runGlobal("var world = { door1: { open: true }, door2: { open: true } };", "init");
        Object d1 = js.evalGlobal("world.door1", "a");
        Object d1again = js.get(js.evalGlobal("world", "b"), "door1");
        Object d2 = js.evalGlobal("world.door2", "c");
        assertTrue(js.identical(d1, d1again));
        assertFalse(js.identical(d1, d2));
        assertTrue(js.identical(js.fromJava("a"), js.evalGlobal("'a'", "s")));
        assertTrue(js.identical(js.fromJava(1), js.evalGlobal("1", "n")));
        assertFalse(js.identical(js.undefined(), js.evalGlobal("null", "n")));
    }

    @Test
    void valueHelpers() {
        Object o = js.newObject();
        assertTrue(js.isUndefined(js.get(o, "missing")));
        js.put(o, "b", true);
        js.put(o, "a", "x");
        js.put(o, "n", 2.5);
        assertEquals(List.of("b", "a", "n"), js.keys(o));
        assertEquals(Boolean.TRUE, js.toJava(js.get(o, "b")));
        assertEquals("x", js.toJava(js.get(o, "a")));
        assertEquals(2.5, js.toJava(js.get(o, "n")));
        js.remove(o, "a");
        assertEquals(List.of("b", "n"), js.keys(o));
        assertEquals(null, js.toJava(o));
        Object nul = js.evalGlobal("null", "n");
        assertTrue(js.isNull(nul));
        assertFalse(js.isUndefined(nul));
        assertTrue(js.isUndefined(js.undefined()));
        assertFalse(js.isNull(js.undefined()));
        assertEquals("undefined", js.typeOf(js.undefined()));
        assertEquals("number", js.typeOf(js.fromJava(3)));
        assertEquals("string", js.typeOf(js.fromJava("s")));
        assertEquals("boolean", js.typeOf(js.fromJava(false)));
        assertThrows(IllegalArgumentException.class, () -> js.fromJava(new Object()));
    }

    @Test
    void displayIsShortAndLooksLikeJavaScript() {
        assertEquals("1", js.display(js.fromJava(1)));
        assertEquals("1.5", js.display(js.fromJava(1.5)));
        assertEquals("\"hi\"", js.display(js.fromJava("hi")));
        assertEquals("undefined", js.display(js.undefined()));
        assertEquals("null", js.display(js.evalGlobal("null", "n")));
        assertEquals("[1, \"a\"]", js.display(js.evalGlobal("[1, 'a']", "a")));
        assertEquals("{door: {...}, n: 2}", js.display(js.evalGlobal("{door: {open: true}, n: 2}", "o")));
        assertEquals("Door {open: false}", js.display(js.evalGlobal(
                "(function () { function Door() { this.open = false; } return new Door(); })()", "d")));
        assertEquals("function f", js.display(js.evalGlobal("function f() {}", "f")));
        String longer = js.display(js.evalGlobal("'" + "x".repeat(500) + "'", "l"));
        assertTrue(longer.length() <= 120, longer);
    }

    @Test
    void aClosedRuntimeRefusesWork() {
        js.close();
        assertThrows(IllegalStateException.class, () -> js.runGlobal("1", "x"));
        js.close();
    }
}
