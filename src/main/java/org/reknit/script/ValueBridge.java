package org.reknit.script;

import java.util.ArrayList;
import java.util.List;
import org.graalvm.polyglot.Context;
import org.graalvm.polyglot.Value;

/**
 * The value part of {@link GraalScriptRuntime}: JS values as the engine sees them (opaque handles), slot reads
 * and writes, and conversions of primitives. Every touch goes through the {@link TimedExecutor}, because a
 * model's object may be a Proxy whose traps run code.
 */
final class ValueBridge {
    private final Context context;
    private final JsHelpers helpers;
    private final TimedExecutor executor;

    ValueBridge(Context context, JsHelpers helpers, TimedExecutor executor) {
        this.context = context;
        this.helpers = helpers;
        this.executor = executor;
    }

    private static final String READING = "reading a value";

    Object newObject() {
        return executor.timed(READING, 1, TimedExecutor.EXECUTE, helpers.newObject, NO_ARGUMENTS, null);
    }

    private static final Object[] NO_ARGUMENTS = new Object[0];

    Object get(Object object, String key) {
        Value o = value(object);
        if (!o.hasMembers()) {
            return helpers.undefined;
        }
        Value member = executor.timed("reading", 1, TimedExecutor.GET, o, key, null);
        return member == null ? helpers.undefined : member;
    }

    void put(Object object, String key, Object value) {
        Value o = value(object);
        if (!o.hasMembers()) {
            throw new IllegalArgumentException("cannot set '" + key + "' on " + display(o) + ": not an object");
        }
        executor.timed("setting", 1, TimedExecutor.PUT, o, key, value);
    }

    void remove(Object object, String key) {
        Value o = value(object);
        if (o.hasMembers()) {
            executor.timed("deleting", 1, TimedExecutor.REMOVE, o, key, null);
        }
    }

    List<String> keys(Object object) {
        Value o = value(object);
        if (!o.hasMembers()) {
            return List.of();
        }
        Value array = executor.timed("listing the keys of an object", 1, TimedExecutor.CALL1, helpers.keys, o, null);
        List<String> keys = new ArrayList<>((int) array.getArraySize());
        for (long i = 0; i < array.getArraySize(); i++) {
            keys.add(array.getArrayElement(i).asString());
        }
        return keys;
    }

    Object undefined() {
        return helpers.undefined;
    }

    /** Java null counts as undefined: it is what an absent value looks like on the Java side. */
    boolean isUndefined(Object value) {
        if (value == null) {
            return true;
        }
        Value v = value(value);
        // What get returns for an absent slot, the commonest undefined: known without two calls into the context.
        if (v == helpers.undefined) return true;
        return v.isNull() && executor.timed(READING, 1, TimedExecutor.CALL1, helpers.isUndefined, v, null).asBoolean();
    }

    boolean isNull(Object value) {
        if (value == null) {
            return false;
        }
        Value v = value(value);
        if (v == helpers.undefined) return false;
        return v.isNull() && !executor.timed(READING, 1, TimedExecutor.CALL1, helpers.isUndefined, v, null).asBoolean();
    }

    boolean identical(Object a, Object b) {
        return executor.timed(READING, 1, TimedExecutor.CALL2, helpers.same, value(a), value(b)).asBoolean();
    }

    Object fromJava(Object value) {
        executor.requireOpen();
        if (value == null || value instanceof String || value instanceof Boolean) {
            return context.asValue(value);
        }
        if (value instanceof Character c) {
            return context.asValue(String.valueOf(c));
        }
        if (value instanceof Number n) {
            return context.asValue(n.doubleValue());
        }
        if (value instanceof Value v) {
            return value(v);
        }
        throw new IllegalArgumentException("not a string, number or boolean: " + value.getClass().getName());
    }

    /** Primitives only: an object is never converted, so no valueOf or toString of a model's runs. */
    Object toJava(Object value) {
        if (value == null) {
            return null;
        }
        Value v = value(value);
        if (v.isBoolean()) {
            return v.asBoolean();
        }
        if (v.isString()) {
            return v.asString();
        }
        if (v.isNumber() && v.fitsInDouble()) {
            return v.asDouble();
        }
        return null;
    }

    /**
     * Built from own data properties by a helper that uses only the built-ins it captured (JsHelpers); a
     * value whose Proxy traps throw or run too long is shown as such instead of failing the caller.
     */
    String display(Object value) {
        if (value == null) {
            return "undefined";
        }
        try {
            return executor.timed("describing a value", 1, TimedExecutor.CALL1, helpers.display, value(value), null).asString();
        } catch (ScriptFailure f) {
            return f.reason() == ScriptFailure.Reason.TIMEOUT ? "[an object whose inspection did not end]"
                    : "[an object that cannot be shown]";
        }
    }

    String typeOf(Object value) {
        if (value == null) {
            return "undefined";
        }
        return executor.timed(READING, 1, TimedExecutor.CALL1, helpers.typeOf, value(value), null).asString();
    }

    /** A handle from this runtime, or a Java string/number/boolean to convert. */
    Value value(Object object) {
        executor.requireOpen();
        if (object == null) {
            return helpers.undefined;
        }
        if (object instanceof Value v) {
            if (v.getContext() != null && !v.getContext().equals(context)) {
                throw new IllegalArgumentException("value belongs to another script runtime: " + v);
            }
            return v;
        }
        return context.asValue(object);
    }
}
