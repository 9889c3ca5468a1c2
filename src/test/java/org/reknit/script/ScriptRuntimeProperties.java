package org.reknit.script;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import java.util.Optional;
import net.jqwik.api.Arbitraries;
import net.jqwik.api.Arbitrary;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.Provide;
import net.jqwik.api.lifecycle.AfterContainer;

/**
 * Sources made of the tokens that break wrappers (brackets, comment and string openers, a statement
 * with a visible effect): compiling or checking one never runs it, never fails with anything but a
 * SYNTAX failure, and agrees with {@code syntaxError}.
 */
class ScriptRuntimeProperties {
    private static final GraalScriptRuntime JS = new GraalScriptRuntime(ScriptPolicy.sandboxed());
    private static final List<String> TOKENS = List.of("(", ")", "{", "}", "[", "]", ";", ",", "1", "x", "\n", " ",
            "\"", "'", "`", "${", "/*", "*/", "//", "/", "function(){", "return", "var", "=",
            " ran = true; ", " globalThis.ran = true; ", "while(true){}", "})", "}); (function(){", "<!--", "-->");

    @AfterContainer
    static void close() {
        JS.close();
    }

    @Provide
    Arbitrary<List<String>> batches() {
        return sources().list().ofMinSize(2).ofMaxSize(6);
    }

    /** Bodies next to each other in one batch may join through comments, strings and templates: still nothing runs. */
    @Property(tries = 200)
    void precompilingABatchRunsNothingAndChangesNoAnswer(@ForAll("batches") List<String> sources) {
        try (GraalScriptRuntime batch = new GraalScriptRuntime(ScriptPolicy.sandboxed())) {
            batch.runGlobal("var ran = false;", "reset");
            List<ScriptRequest> requests = new java.util.ArrayList<>();
            for (String source : sources) {
                for (ScriptMode mode : ScriptMode.values()) requests.add(new ScriptRequest(source, mode, List.of("$this"), "fuzz"));
            }
            batch.precompile(requests);
            assertEquals(Boolean.FALSE, batch.toJava(batch.evalGlobal("ran", "check")), "precompiling ran: " + sources);
            for (ScriptRequest r : requests) {
                String alone = outcome(JS, r);
                assertEquals(alone, outcome(batch, r), "after precompile, for " + r.mode() + " " + r.source());
            }
            assertEquals(Boolean.FALSE, batch.toJava(batch.evalGlobal("ran", "check")), "compiling ran: " + sources);
        }
    }

    private static String outcome(GraalScriptRuntime js, ScriptRequest r) {
        try {
            js.compile(r.source(), r.mode(), r.parameters(), r.origin());
            return "compiled";
        } catch (ScriptFailure f) {
            return f.reason() + ": " + f.getMessage();
        }
    }

    @Provide
    Arbitrary<String> sources() {
        return Arbitraries.of(TOKENS).list().ofMaxSize(12).map(tokens -> String.join("", tokens));
    }

    @Property(tries = 400)
    void compilingRunsNothingAndAgreesWithSyntaxError(@ForAll("sources") String source) {
        JS.runGlobal("var ran = false;", "reset");
        for (ScriptMode mode : ScriptMode.values()) {
            Optional<String> error = JS.syntaxError(source, mode);
            try {
                JS.compile(source, mode, List.of("$this"), "fuzz");
                assertTrue(error.isEmpty(), "compiled although syntaxError said " + error + ": " + source);
            } catch (ScriptFailure f) {
                assertEquals(ScriptFailure.Reason.SYNTAX, f.reason(), source);
                assertEquals(error.orElse("(none)"), f.getMessage(), source);
                assertTrue(f.getMessage().matches("line \\d+: .+"), f.getMessage());
            }
        }
        assertEquals(Boolean.FALSE, JS.toJava(JS.evalGlobal("ran", "check")), "compiling ran: " + source);
    }
}
