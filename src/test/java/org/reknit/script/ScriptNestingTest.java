package org.reknit.script;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import java.util.Optional;

import org.junit.jupiter.api.Test;

/**
 * Reknit's own nesting bound: a script is too deep by the same rule on every JVM (the parser's stack is not),
 * and only brackets that are code count.
 */
class ScriptNestingTest {
    private static final int BOUND = ScriptNesting.MAX_DEPTH;

    @Test
    void oneBracketPastTheBoundIsTooDeepAndTheBoundItselfIsNot() {
        assertEquals(Optional.empty(), ScriptNesting.tooDeep("(".repeat(BOUND) + "1" + ")".repeat(BOUND)));
        String deeper = "(".repeat(BOUND + 1) + "1" + ")".repeat(BOUND + 1);
        assertEquals(Optional.of("line 1: nested too deeply to parse (brackets more than 100 deep)"), ScriptNesting.tooDeep(deeper));
        assertTrue(ScriptNesting.tooDeep("[".repeat(60) + "{a:".repeat(41) + "1").isPresent(), "every kind of bracket counts");
    }

    @Test
    void theMessageNamesTheLineWhereTheBoundIsPassed() {
        String source = "var a = 1;\n// ((((\nvar b =\n" + "(".repeat(BOUND + 1) + "1" + ")".repeat(BOUND + 1);
        assertEquals("line 4", ScriptNesting.tooDeep(source).orElseThrow().split(":")[0]);
    }

    @Test
    void bracketsThatAreNotCodeDoNotCount() {
        String many = "(".repeat(3 * BOUND) + "[".repeat(BOUND) + "{".repeat(BOUND);
        for (String source : List.of(
                "'" + many + "'", "\"" + many + "\\\"\"", "`" + many + "`", "// " + many, "/* " + many + " */",
                "x = /" + many.replace("(", "\\(").replace("[", "\\[") + "/g", "return /[(/ + /[[/.source",
                "`${ '" + many + "' }`")) {
            assertEquals(Optional.empty(), ScriptNesting.tooDeep(source), source);
        }
        assertEquals(Optional.empty(), ScriptNesting.tooDeep(("(1) / (2) / " + "(".repeat(BOUND) + ")".repeat(BOUND) + ";\n").repeat(3)),
                "a '/' after a closing bracket divides, and closed brackets do not add up");
    }

    @Test
    void aTemplateSubstitutionIsABracket() {
        String nested = "`${".repeat(BOUND + 1) + "1" + "}`".repeat(BOUND + 1);
        assertTrue(ScriptNesting.tooDeep(nested).isPresent());
        assertEquals(Optional.empty(), ScriptNesting.tooDeep("`${".repeat(BOUND) + "1" + "}`".repeat(BOUND)));
    }

    /**
     * The bound keeps the outcome the JVM's: every shape nested as deep as the bound allows still parses here,
     * so a model valid on one JVM is valid on the other, and one bracket more is refused by every entry point.
     */
    @Test
    void atTheBoundEveryShapeParsesAndPastItEveryEntryPointRefuses() {
        try (GraalScriptRuntime runtime = new GraalScriptRuntime(ScriptPolicy.sandboxed())) {
            for (String[] shape : new String[][]{{"(", "1", ")"}, {"[", "1", "]"}, {"{a:", "1", "}"},
                    {"f(", "1", ")"}, {"(function(){ return ", "1", "; })()"}}) {
                int levels = shape[0].equals("(function(){ return ") ? BOUND / 2 : BOUND;
                String atBound = shape[0].repeat(levels) + shape[1] + shape[2].repeat(levels);
                assertEquals(Optional.empty(), runtime.syntaxError(atBound, ScriptMode.EXPRESSION), atBound);
                String pastBound = "(" + atBound + ")";
                assertTrue(runtime.syntaxError(pastBound, ScriptMode.EXPRESSION).orElse("").contains("nested too deeply"), shape[0]);
                assertTrue(runtime.expressionError(pastBound).orElse("").contains("nested too deeply"), shape[0]);
                assertTrue(runtime.globalSyntaxError("var x = " + pastBound).orElse("").contains("nested too deeply"), shape[0]);
                ScriptFailure compiled = assertThrows(ScriptFailure.class,
                        () -> runtime.compile(pastBound, ScriptMode.EXPRESSION, List.of(), "deep.xml:3"));
                assertEquals(ScriptFailure.Reason.SYNTAX, compiled.reason());
                ScriptFailure ran = assertThrows(ScriptFailure.class, () -> runtime.runGlobal("var x = " + pastBound, "init.js"));
                assertEquals(ScriptFailure.Reason.SYNTAX, ran.reason());
            }
        }
    }

    @Test
    void aPrecompiledBatchLeavesATooDeepSourceToCompileWhichRefusesIt() {
        String deep = "(".repeat(BOUND + 1) + "true" + ")".repeat(BOUND + 1);
        try (GraalScriptRuntime runtime = new GraalScriptRuntime(ScriptPolicy.sandboxed())) {
            runtime.precompile(List.of(new ScriptRequest("true", ScriptMode.EXPRESSION, List.of(), "a.xml:1"),
                    new ScriptRequest(deep, ScriptMode.EXPRESSION, List.of(), "a.xml:2")));
            ScriptFailure failure = assertThrows(ScriptFailure.class, () -> runtime.compile(deep, ScriptMode.EXPRESSION, List.of(), "a.xml:2"));
            assertTrue(failure.getMessage().contains("nested too deeply"), failure::getMessage);
        }
    }
}
