package org.reknit.script;

import java.io.InputStream;
import java.io.OutputStream;
import java.util.List;
import java.util.Objects;
import java.util.Optional;
import org.graalvm.polyglot.Context;
import org.graalvm.polyglot.EnvironmentAccess;
import org.graalvm.polyglot.HostAccess;
import org.graalvm.polyglot.PolyglotAccess;
import org.graalvm.polyglot.Source;
import org.graalvm.polyglot.Value;
import org.graalvm.polyglot.io.IOAccess;

/**
 * {@link ScriptRuntime} on GraalJS. One context is the one global scope. Three parts share it: the
 * {@link ScriptCompiler} (sources into functions, once), the {@link TimedExecutor} (every touch of the script
 * world, time-bounded, failures translated) and the {@link ValueBridge} (JS values, slots, conversions).
 * See docs/SCRIPTS.md for the sandbox and the timeout mechanism.
 */
public final class GraalScriptRuntime implements ScriptRuntime {
    private final ScriptPolicy policy;
    private final Context context;
    private final JsHelpers helpers;
    private final ScriptCompiler compiler;
    private final TimedExecutor executor;
    private final ValueBridge values;
    /** Null unless the policy asks for snapshots ({@link ScriptPolicy#snapshots()}). */
    private final WorldGraph world;

    /** Script output ({@code print}, {@code console.log}) goes to standard error, keeping stdout for reports. */
    public GraalScriptRuntime(ScriptPolicy policy) {
        this(policy, System.err);
    }

    public GraalScriptRuntime(ScriptPolicy policy, OutputStream scriptOutput) {
        this.policy = Objects.requireNonNull(policy, "policy");
        this.context = policy.trusted() ? trustedContext(policy, scriptOutput) : sandboxedContext(policy, scriptOutput);
        try {
            if (!policy.trusted()) {
                SandboxPrelude.install(context);
            }
            this.helpers = new JsHelpers(context);
        } catch (RuntimeException e) {
            context.close(true);
            throw e;
        }
        long millis = policy.timeout() == null ? 0 : policy.timeout().toMillis();
        this.compiler = new ScriptCompiler(policy, context, helpers);
        FailureTranslator failures = new FailureTranslator(helpers, millis, compiler::userFrame);
        compiler.failures(failures);
        Watchdog watchdog = millis > 0 || policy.budget().bounded()
                ? new Watchdog(context, policy.timeout(), policy.budget()) : null;
        this.executor = new TimedExecutor(context, failures, watchdog);
        this.values = new ValueBridge(context, helpers, executor);
        try {
            this.world = policy.snapshots() ? new WorldGraph(context, executor, policy.trusted()) : null;
        } catch (RuntimeException e) {
            context.close(true);
            throw e;
        }
    }

    private static Context sandboxedContext(ScriptPolicy policy, OutputStream out) {
        return Context.newBuilder("js")
                .engine(SharedEngines.forPolicy(policy))
                .allowHostAccess(HostAccess.NONE)
                .allowHostClassLookup(className -> false)
                .allowHostClassLoading(false)
                .allowIO(IOAccess.NONE)
                .allowCreateThread(false)
                .allowNativeAccess(false)
                .allowCreateProcess(false)
                .allowEnvironmentAccess(EnvironmentAccess.NONE)
                .allowPolyglotAccess(PolyglotAccess.NONE)
                .allowValueSharing(false)
                .in(InputStream.nullInputStream())
                .out(out)
                .err(out)
                .build();
    }

    private static Context trustedContext(ScriptPolicy policy, OutputStream out) {
        return Context.newBuilder("js")
                .engine(SharedEngines.forPolicy(policy))
                .allowAllAccess(true)
                .allowExperimentalOptions(true)
                .option("js.nashorn-compat", "true")
                .allowValueSharing(false)
                .out(out)
                .err(out)
                .build();
    }

    public ScriptPolicy policy() {
        return policy;
    }

    /** How many sources were turned into functions; tests use it to prove nothing compiles per call. */
    int compilations() {
        return compiler.compilations();
    }

    @Override
    public CompiledScript compile(String source, ScriptMode mode, List<String> parameters, String origin) {
        executor.requireOpen();
        return compiler.compile(source, mode, parameters, origin);
    }

    @Override
    public void precompile(List<ScriptRequest> requests) {
        executor.requireOpen();
        compiler.precompile(requests);
    }

    @Override
    public Object call(CompiledScript script, Object... arguments) {
        GraalCompiledScript own = own(script);
        Value result = executor.call(own.origin(), own.function(), arguments);
        return own.mode() == ScriptMode.PROGRAM ? helpers.undefined : result;
    }

    /** Only a primitive is a condition's value: an object is never converted (no valueOf, no toString). */
    @Override
    public Truth condition(CompiledScript script, Object... arguments) {
        GraalCompiledScript own = own(script);
        Value result = executor.call(own.origin(), own.function(), arguments);
        if (result.isBoolean()) {
            return Truth.of(result.asBoolean());
        }
        if (result.isNull()) {
            return Truth.UNKNOWN;
        }
        throw new ScriptFailure(ScriptFailure.Reason.NOT_BOOLEAN, own.origin(),
                "returned " + display(result) + ", not a boolean");
    }

    private GraalCompiledScript own(CompiledScript script) {
        if (script instanceof GraalCompiledScript graal && graal.owner() == compiler) {
            return graal;
        }
        throw new IllegalArgumentException("script was compiled by another runtime: " + script);
    }

    /**
     * The thread confinement of this runtime: while a thread is inside it (a session enters it for a whole
     * run), every call from another thread is refused at once, and the thread inside is never disturbed.
     */
    public OneThreadAtATime confinement() {
        return executor.confinement();
    }

    @Override
    public boolean enter() {
        return executor.confinement().enter();
    }

    @Override
    public void leave(boolean entered) {
        executor.confinement().leave(entered);
    }

    /** The failure for a spent run budget ({@link #budgetSpentKind()} not null). */
    public RunBudgetSpent budgetSpent() {
        return executor.budgetSpent();
    }

    /** Starts the wall clock of the run's budget ({@link ScriptPolicy#budget()}); a no-op without one. */
    public void startRunClock() {
        executor.startRunClock();
    }

    /** Stops the run's wall clock at the end of a {@code run}/{@code runSteps}: a pause spends none of the budget. */
    public void stopRunClock() {
        executor.stopRunClock();
    }

    /** {@return what the run spent of its budget (wall time in its calls, script time), for a snapshot} */
    public RunBudget.Used budgetUsed() {
        return executor.budgetUsed();
    }

    /**
     * Goes on from a snapshot's budget: a restored run has the rest of it, not a fresh one.
     *
     * @param used what {@link #budgetUsed()} said in the run that was snapshot
     */
    public void resumeBudget(RunBudget.Used used) {
        executor.resumeBudget(used);
    }

    /** Which of the run's budgets is spent, or null. */
    public RunBudget.Kind budgetSpentKind() {
        return executor.budgetSpentKind();
    }

    /** About how long scripts ran so far (sampled; 0 without a watchdog). */
    public long scriptMillis() {
        return executor.scriptMillis();
    }

    @Override
    public void runGlobal(String program, String origin) {
        ScriptNesting.tooDeep(program).ifPresent(message -> {
            throw new ScriptFailure(ScriptFailure.Reason.SYNTAX, origin, message);
        });
        if (world != null) world.noted(program, origin);
        executor.timed(origin, ScriptCompiler.lineCount(program), executor.eval, null,
                Source.newBuilder("js", program, origin).buildLiteral(), null);
    }

    /** Refuses, as SYNTAX, a source that is not exactly one expression ({@link #expressionError}). */
    @Override
    public Object evalGlobal(String expression, String origin) {
        expressionError(expression).ifPresent(message -> {
            throw new ScriptFailure(ScriptFailure.Reason.SYNTAX, origin, message);
        });
        String wrapped = "(" + ScriptCompiler.withoutTrailingSemicolons(expression) + "\n)";
        return executor.timed(origin, ScriptCompiler.lineCount(expression), executor.eval, null,
                Source.newBuilder("js", wrapped, origin).buildLiteral(), null);
    }

    /**
     * Whether the source is one expression and nothing else: it parses as {@code (E)} and as {@code [E]}
     * ({@code 1); f(); (2} closes the first bracket early and goes on with statements).
     */
    @Override
    public Optional<String> expressionError(String source) {
        executor.requireOpen();
        return compiler.expressionError(source);
    }

    @Override
    public Optional<String> syntaxError(String source, ScriptMode mode) {
        executor.requireOpen();
        return compiler.syntaxError(source, mode);
    }

    @Override
    public Optional<String> globalSyntaxError(String program) {
        executor.requireOpen();
        return compiler.globalSyntaxError(program);
    }

    @Override
    public Object newObject() {
        return values.newObject();
    }

    @Override
    public Object get(Object object, String key) {
        return values.get(object, key);
    }

    @Override
    public void put(Object object, String key, Object value) {
        values.put(object, key, value);
    }

    @Override
    public void remove(Object object, String key) {
        values.remove(object, key);
    }

    @Override
    public List<String> keys(Object object) {
        return values.keys(object);
    }

    @Override
    public Object undefined() {
        return values.undefined();
    }

    @Override
    public boolean isUndefined(Object value) {
        return values.isUndefined(value);
    }

    @Override
    public boolean isNull(Object value) {
        return values.isNull(value);
    }

    @Override
    public boolean identical(Object a, Object b) {
        return values.identical(a, b);
    }

    @Override
    public Object fromJava(Object value) {
        return values.fromJava(value);
    }

    @Override
    public Object toJava(Object value) {
        return values.toJava(value);
    }

    @Override
    public String display(Object value) {
        return values.display(value);
    }

    @Override
    public String typeOf(Object value) {
        return values.typeOf(value);
    }

    /**
     * Notes the objects and functions the init scripts made, by the path at which they are found from the
     * globals: call it once, right after the init scripts, in the run that will be snapshot and in the one that
     * restores it ({@link #saveWorld}, {@link #loadWorld}). Nothing without snapshots.
     */
    public void rememberInitWorld() {
        if (world != null) world.rememberInitWorld();
    }

    /** {@return whether this runtime can write and read its world ({@link ScriptPolicy#snapshots()})} */
    public boolean keepsWorld() {
        return world != null;
    }

    private WorldGraph world() {
        if (world == null) {
            throw new IllegalStateException("this script runtime was made without snapshots (ScriptPolicy.withSnapshots(true))");
        }
        return world;
    }

    /**
     * The model's globals and the given values as JSON text (docs/SESSIONS.md, "Snapshot and restore").
     *
     * @param labels how a refusal names each root ({@code $this of Transport/navigate})
     * @param roots  JS values of this runtime to keep with the globals, sharing their objects
     * @return the world as JSON
     * @throws WorldNotKept naming the path to a value that cannot be kept
     */
    public com.fasterxml.jackson.databind.JsonNode saveWorld(List<String> labels, List<Object> roots) {
        return world().write(labels, roots);
    }

    /**
     * Rebuilds, after the init scripts ran again and {@link #rememberInitWorld()}, the world {@link #saveWorld}
     * wrote; returns the roots, in order.
     *
     * @param json what {@link #saveWorld} returned
     * @return the roots' values in this runtime
     */
    public List<Object> loadWorld(com.fasterxml.jackson.databind.JsonNode json) {
        return world().read(json);
    }

    @Override
    public void close() {
        if (executor.isClosed()) {
            return;
        }
        executor.close();
        context.close(true);
    }
}
