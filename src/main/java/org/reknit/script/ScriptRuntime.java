package org.reknit.script;

import java.util.List;
import java.util.Optional;

/**
 * The one JavaScript runtime of an engine: a single global scope (init scripts, world state), scripts
 * compiled once and cached, every call bounded in time and sandboxed unless the policy trusts the model.
 * JS values cross this interface as opaque {@code Object} handles; use the helpers here to read them.
 * Not thread-safe: one runtime per engine, used from one thread at a time.
 */
public interface ScriptRuntime extends AutoCloseable {

    /** Compiles (or returns the cached compilation of) a source as a function of {@code parameters}. */
    CompiledScript compile(String source, ScriptMode mode, List<String> parameters, String origin);

    /**
     * Compiles many scripts at once, ahead of the {@link #compile} calls that will then find them done:
     * one parse instead of one per script, which is most of the cost of loading a large model. Best
     * effort: a script that would fail to compile is left out, and {@link #compile} reports it where it
     * always does. A runtime may do nothing here.
     */
    default void precompile(List<ScriptRequest> requests) {
    }

    /**
     * Makes the calling thread the one inside this runtime until {@link #leave}, for a piece of work of many calls
     * (an engine step): a second thread is then refused at the start of its own piece, before it changes anything,
     * and the calls inside pay a read each instead of a claim each. A runtime without confinement does nothing.
     *
     * @return whether this call made the thread the one inside (pass it to {@link #leave})
     * @throws IllegalStateException when another thread is inside
     */
    default boolean enter() {
        return false;
    }

    /** Ends what {@link #enter} began; {@code entered} is what it returned. */
    default void leave(boolean entered) {
    }

    /** Calls a compiled script; for an expression the result is its value, for a program undefined. */
    Object call(CompiledScript script, Object... arguments);

    /** Calls a compiled expression as a condition: boolean gives TRUE/FALSE, undefined/null UNKNOWN. */
    Truth condition(CompiledScript script, Object... arguments);

    /** Runs a program in the global scope (init scripts, scenario events). */
    void runGlobal(String program, String origin);

    /** Evaluates one expression in the global scope (object values, scenario inputs); see {@link #expressionError}. */
    Object evalGlobal(String expression, String origin);

    /** A problem in the syntax of a source, without running it: "line N: message", or empty. */
    Optional<String> syntaxError(String source, ScriptMode mode);

    /**
     * As {@link #syntaxError} for a program that {@link #runGlobal} will run: unlike a compiled program,
     * which is a function body, it may not {@code return}.
     */
    default Optional<String> globalSyntaxError(String program) {
        return syntaxError(program, ScriptMode.PROGRAM);
    }

    /**
     * As {@link #syntaxError} for a source that {@link #evalGlobal} will evaluate: it must be exactly one
     * expression, with no statements after a bracket it closes early ({@code 1); doIt(); (2}).
     */
    default Optional<String> expressionError(String source) {
        return syntaxError(source, ScriptMode.EXPRESSION);
    }

    /** A new empty JS object, e.g. a task instance's {@code $this}. */
    Object newObject();

    /** A property of a JS object; {@link #undefined()} if absent. */
    Object get(Object object, String key);

    void put(Object object, String key, Object value);

    void remove(Object object, String key);

    /** Own enumerable keys of a JS object, in JS order. */
    List<String> keys(Object object);

    Object undefined();

    boolean isUndefined(Object value);

    boolean isNull(Object value);

    /** JavaScript {@code ===}. */
    boolean identical(Object a, Object b);

    /** A Java string, number or boolean as a JS value. */
    Object fromJava(Object value);

    /** The value as a Java String/Double/Boolean when it is a JS primitive, else null. */
    Object toJava(Object value);

    /** A short printable form, as the trace shows it. */
    String display(Object value);

    /** {@code typeof value}. */
    String typeOf(Object value);

    @Override
    void close();
}
