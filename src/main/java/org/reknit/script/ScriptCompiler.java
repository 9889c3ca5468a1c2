package org.reknit.script;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.Optional;
import java.util.regex.Pattern;
import org.graalvm.polyglot.Context;
import org.graalvm.polyglot.PolyglotException;
import org.graalvm.polyglot.Source;
import org.graalvm.polyglot.Value;

/**
 * The compiling part of {@link GraalScriptRuntime}: sources wrapped into non-strict functions of their
 * parameters (so that scripts may assign globals, as under Nashorn), each evaluated once per (mode,
 * parameters, source) and kept; many at once in a batch ({@code precompile}); syntax checks that run nothing.
 * Why a batch, and what keeps it safe: docs/SCRIPTS.md.
 */
final class ScriptCompiler {
    private static final Pattern IDENTIFIER = Pattern.compile("[A-Za-z_$][A-Za-z0-9_$]*");

    private final ScriptPolicy policy;
    private final Context context;
    private final JsHelpers helpers;
    /** Set once, right after construction: the translator maps frames of batches back through this compiler. */
    private FailureTranslator failures;
    private final Map<FunctionKey, Value> functions = new HashMap<>();
    private final Map<ScriptKey, GraalCompiledScript> scripts = new HashMap<>();
    private int compilations;
    private int batches;
    /** For each precompiled batch (by source name): the first line of each function and its origin. */
    private final Map<String, java.util.TreeMap<Integer, String>> batchOrigins = new HashMap<>();
    /** For each JVM-wide source this runtime evaluated ({@link SharedSources}): the origin it stands for here. */
    private final Map<String, String> sharedOrigins = new HashMap<>();

    private record FunctionKey(ScriptMode mode, List<String> parameters, String source) {
    }

    private record ScriptKey(FunctionKey function, String origin) {
    }

    ScriptCompiler(ScriptPolicy policy, Context context, JsHelpers helpers) {
        this.policy = policy;
        this.context = context;
        this.helpers = helpers;
    }

    void failures(FailureTranslator translator) {
        this.failures = translator;
    }

    /** How many sources were turned into functions. */
    int compilations() {
        return compilations;
    }

    CompiledScript compile(String source, ScriptMode mode, List<String> parameters, String origin) {
        Objects.requireNonNull(source, "source");
        Objects.requireNonNull(mode, "mode");
        Objects.requireNonNull(origin, "origin");
        List<String> params = checkedParameters(parameters);
        FunctionKey functionKey = new FunctionKey(mode, params, source);
        ScriptKey scriptKey = new ScriptKey(functionKey, origin);
        GraalCompiledScript cached = scripts.get(scriptKey);
        if (cached != null) {
            return cached;
        }
        Value function = functions.get(functionKey);
        if (function == null) {
            function = evaluateWrapper(functionKey, origin);
            functions.put(functionKey, function);
        }
        GraalCompiledScript script = new GraalCompiledScript(source, params, mode, origin, function, this);
        scripts.put(scriptKey, script);
        return script;
    }

    void precompile(List<ScriptRequest> requests) {
        Map<FunctionKey, String> pending = new java.util.LinkedHashMap<>();
        // callers pass the same few parameter lists thousands of times: check each list once
        Map<List<String>, List<String>> checked = new java.util.IdentityHashMap<>();
        for (ScriptRequest r : requests) {
            List<String> params = checked.get(r.parameters());
            if (params == null) {
                try {
                    params = checkedParameters(r.parameters());
                } catch (IllegalArgumentException e) {
                    continue;
                }
                checked.put(r.parameters(), params);
            }
            FunctionKey key = new FunctionKey(r.mode(), params, r.source());
            if (functions.containsKey(key) || pending.containsKey(key)) continue;
            // In the batch, a body that closes its wrapper early would run code at once. Only a template
            // literal or a block comment can span the line ends of the wrapper and so turn one body's text
            // into code next to another's: bodies with either are compiled one by one, by compile(). In
            // the rest every wrapper token stays code, and closing a wrapper takes a '}' of the user's own:
            // such a body must parse on its own first. A syntax error is left for compile() to report.
            String source = key.source();
            if (source.indexOf('`') >= 0 || source.contains("/*") || ScriptNesting.tooDeep(source).isPresent()) continue;
            if (source.indexOf('}') >= 0 && !CheckedBodies.passed(checkedKey(key))
                    && bodyError(source, key.mode(), key.parameters()).isPresent()) {
                continue;
            }
            pending.put(key, r.origin());
        }
        if (pending.isEmpty()) return;
        List<Map.Entry<FunctionKey, String>> batch = new ArrayList<>(pending.entrySet());
        List<CheckedBodies.Key> keys = new ArrayList<>(batch.size());
        for (Map.Entry<FunctionKey, String> e : batch) keys.add(checkedKey(e.getKey()));
        Source[] shared = SharedSources.sources(keys, k -> wrap(k.source(), k.mode(), k.parameters()));
        List<Map.Entry<FunctionKey, String>> unshared = new ArrayList<>();
        for (int i = 0; i < shared.length; i++) {
            if (shared[i] == null || !evaluateShared(batch.get(i).getKey(), shared[i], batch.get(i).getValue())) {
                unshared.add(batch.get(i));
            }
        }
        if (!unshared.isEmpty()) evaluateBatch(unshared);
    }

    /** A function from the JVM's source of this text: the engine parsed it once, this context only makes it. */
    private boolean evaluateShared(FunctionKey key, Source source, String origin) {
        Value function;
        try {
            function = context.eval(source);
        } catch (PolyglotException e) {
            return false;
        }
        if (!function.canExecute()) return false;
        functions.put(key, function);
        sharedOrigins.putIfAbsent(source.getName(), origin);
        compilations++;
        return true;
    }

    /**
     * One source for all these functions. When it does not parse (some script has a syntax error), each half
     * is tried on its own, so one bad script costs a few more parses, not the batch; it is left for compile().
     */
    private void evaluateBatch(List<Map.Entry<FunctionKey, String>> batch) {
        StringBuilder text = new StringBuilder("[\n");
        java.util.TreeMap<Integer, String> starts = new java.util.TreeMap<>();
        int line = 2;
        for (Map.Entry<FunctionKey, String> e : batch) {
            String wrapper = wrap(e.getKey().source(), e.getKey().mode(), e.getKey().parameters());
            starts.put(line, e.getValue());
            text.append(wrapper).append(",\n");
            line += lineCount(wrapper);
        }
        text.append("]");
        String name = "reknit-precompiled-" + (++batches);
        Value array = null;
        try {
            array = context.eval(Source.newBuilder("js", text.toString(), name).buildLiteral());
        } catch (PolyglotException e) {
            if (!e.isSyntaxError()) return;
        }
        // A batch that does not come out as one function per script (bodies ran together) is split too.
        if (array == null || !array.hasArrayElements() || array.getArraySize() != batch.size()) {
            if (batch.size() > 1) {
                evaluateBatch(batch.subList(0, batch.size() / 2));
                evaluateBatch(batch.subList(batch.size() / 2, batch.size()));
            }
            return;
        }
        batchOrigins.put(name, starts);
        for (int i = 0; i < batch.size(); i++) {
            Value function = array.getArrayElement(i);
            if (!function.canExecute()) continue;
            functions.put(batch.get(i).getKey(), function);
            compilations++;
        }
    }

    private CheckedBodies.Key checkedKey(FunctionKey key) {
        return new CheckedBodies.Key(policy.trusted(), key.mode(), key.parameters(), key.source());
    }

    /** A frame in a precompiled batch, as the origin and line of the script the user wrote; null otherwise. */
    FailureTranslator.Frame userFrame(String sourceName, int line) {
        String shared = sharedOrigins.get(sourceName);
        if (shared != null) return new FailureTranslator.Frame(shared, line);
        java.util.TreeMap<Integer, String> starts = batchOrigins.get(sourceName);
        if (starts == null) return null;
        Map.Entry<Integer, String> start = starts.floorEntry(line);
        return start == null ? null : new FailureTranslator.Frame(start.getValue(), line - start.getKey() + 1);
    }

    private static List<String> checkedParameters(List<String> parameters) {
        List<String> params = List.copyOf(parameters);
        for (String p : params) {
            if (!IDENTIFIER.matcher(p).matches()) {
                throw new IllegalArgumentException("not a JavaScript parameter name: " + p);
            }
        }
        if (params.stream().distinct().count() != params.size()) {
            throw new IllegalArgumentException("duplicate parameter names: " + params);
        }
        return params;
    }

    private Value evaluateWrapper(FunctionKey key, String origin) {
        Source wrapper = Source.newBuilder("js", wrap(key.source(), key.mode(), key.parameters()), origin).buildLiteral();
        int userLines = lineCount(key.source());
        CheckedBodies.Key checked = checkedKey(key);
        if (!CheckedBodies.passed(checked)) {
            ScriptNesting.tooDeep(key.source()).ifPresent(message -> {
                throw new ScriptFailure(ScriptFailure.Reason.SYNTAX, origin, message);
            });
            try {
                context.parse(wrapper);
            } catch (PolyglotException e) {
                if (e.isResourceExhausted()) throw new ScriptFailure(ScriptFailure.Reason.SYNTAX, origin, "line 1: " + TOO_DEEP);
                throw failures.translate(e, origin, origin, userLines);
            }
            bodyError(key.source(), key.mode(), key.parameters()).ifPresent(message -> {
                throw new ScriptFailure(ScriptFailure.Reason.SYNTAX, origin, message);
            });
            CheckedBodies.pass(checked);
        }
        try {
            Value function = context.eval(wrapper);
            compilations++;
            return function;
        } catch (PolyglotException e) {
            throw failures.translate(e, origin, origin, userLines);
        }
    }

    /**
     * A source that parses inside the wrapper may still close it early and put code of its own after it
     * ("1) }); doSomething(); ((function(){ (1"), which would run at compile time. The Function constructor
     * parses a body on its own, so it refuses exactly those sources.
     */
    private Optional<String> bodyError(String source, ScriptMode mode, List<String> parameters) {
        try {
            helpers.functionOf.execute(String.join(",", parameters), body(source, mode));
            return Optional.empty();
        } catch (PolyglotException e) {
            return Optional.of(parseProblem(e, "<function>", lineCount(source)));
        }
    }

    /**
     * Why a source does not parse: a syntax error, or nesting so deep that the parser ran out of stack (a
     * thousand brackets do it). Anything else is a defect and is thrown.
     */
    private static String parseProblem(PolyglotException e, String sourceName, int userLines) {
        if (e.isSyntaxError()) return FailureTranslator.syntaxMessage(e, sourceName, userLines);
        // The Function constructor's parser says so with a RangeError rather than a resource exhaustion.
        if (e.isResourceExhausted() || String.valueOf(e.getMessage()).contains("Maximum call stack size exceeded")) {
            return "line 1: " + TOO_DEEP;
        }
        throw e;
    }

    /** Within {@link ScriptNesting}'s bound the parser can still run out of stack: {@code !} a thousand times. */
    private static final String TOO_DEEP = "nested too deeply to parse (the parser ran out of stack)";

    /** The wrapper starts on the user's first line, so line numbers in errors are the user's. */
    static String wrap(String source, ScriptMode mode, List<String> parameters) {
        return "(function(" + String.join(",", parameters) + "){" + body(source, mode) + "})";
    }

    private static String body(String source, ScriptMode mode) {
        return switch (mode) {
            case EXPRESSION -> " return (" + withoutTrailingSemicolons(source) + "\n); ";
            case PROGRAM -> " " + source + "\n";
        };
    }

    /** Disco models often end a condition with ';', which is not part of the expression. */
    static String withoutTrailingSemicolons(String source) {
        int end = source.length();
        while (end > 0 && (source.charAt(end - 1) == ';' || Character.isWhitespace(source.charAt(end - 1)))) {
            end--;
        }
        return source.substring(0, end);
    }

    static int lineCount(String source) {
        int lines = 1;
        for (int i = 0; i < source.length(); i++) {
            if (source.charAt(i) == '\n') {
                lines++;
            }
        }
        return lines;
    }

    /**
     * Whether the source is one expression and nothing else. {@code (E)} parsing is not enough: {@code 1); f(); (2}
     * closes the bracket early and goes on with statements. Such a source closes the first bracket the wrapper
     * opened, so it cannot also parse inside a bracket of another kind: an expression is a source that parses
     * as {@code (E)} and as {@code [E]}.
     */
    Optional<String> expressionError(String source) {
        Optional<String> tooDeep = ScriptNesting.tooDeep(source);
        if (tooDeep.isPresent()) return tooDeep;
        String expression = withoutTrailingSemicolons(source);
        int lines = lineCount(source);
        Optional<String> error = parseError("(" + expression + "\n)", lines);
        if (error.isPresent()) return error;
        if (parseError("[" + expression + "\n]", lines).isPresent()) {
            return Optional.of("line 1: not a single expression: it closes its bracket and goes on with statements");
        }
        return Optional.empty();
    }

    private Optional<String> parseError(String text, int userLines) {
        String name = "syntax-check";
        try {
            context.parse(Source.newBuilder("js", text, name).buildLiteral());
            return Optional.empty();
        } catch (PolyglotException e) {
            return Optional.of(parseProblem(e, name, userLines));
        }
    }

    Optional<String> syntaxError(String source, ScriptMode mode) {
        Optional<String> tooDeep = ScriptNesting.tooDeep(source);
        if (tooDeep.isPresent()) return tooDeep;
        String name = "syntax-check";
        Source wrapper = Source.newBuilder("js", wrap(source, mode, List.of()), name).buildLiteral();
        try {
            context.parse(wrapper);
        } catch (PolyglotException e) {
            return Optional.of(parseProblem(e, name, lineCount(source)));
        }
        return bodyError(source, mode, List.of());
    }

    Optional<String> globalSyntaxError(String program) {
        Optional<String> tooDeep = ScriptNesting.tooDeep(program);
        if (tooDeep.isPresent()) return tooDeep;
        return parseError(program, lineCount(program));
    }
}
