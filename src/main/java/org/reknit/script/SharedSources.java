package org.reknit.script;

import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.function.Function;
import org.graalvm.polyglot.Source;

/**
 * Script wrappers compiled once for the JVM. The shared engine ({@link SharedEngines}) keeps the parse of a
 * {@link Source} for as long as the Source lives and gives it to every context that evaluates it: the
 * context then only makes its own function object, in its own realm, without parsing or building the
 * syntax tree again. So a text that recurs across runtimes (the conditions and probes of generated models
 * of one shape, the models of an embedding server's sessions) gets one Source, named for itself and not
 * for any model (two models' origins must not leak into each other's messages: each runtime maps the name
 * back to its own origin).
 * <p>
 * A text seen for the first time is left to the runtime's batch, which is cheaper for one-off texts; its
 * second sighting, in any runtime of the JVM, gets the shared Source. Only texts that may be compiled
 * without a check are asked for (see {@link ScriptCompiler#precompile}): the same rules as for the batch.
 * Least recently used entries go first; the bounds keep the parses kept alive to a few tens of megabytes.
 */
final class SharedSources {
    static final int MAX_SOURCES = 20_000;
    static final int MAX_SEEN = 50_000;
    static final String NAME_PREFIX = "reknit-shared-";

    private static final Map<CheckedBodies.Key, Source> SOURCES = lru(MAX_SOURCES);
    private static final Map<CheckedBodies.Key, Boolean> SEEN = lru(MAX_SEEN);
    private static long names;

    private SharedSources() {
    }

    private static <V> Map<CheckedBodies.Key, V> lru(int bound) {
        return new LinkedHashMap<>(1024, 0.75f, true) {
            @Override
            protected boolean removeEldestEntry(Map.Entry<CheckedBodies.Key, V> eldest) {
                return size() > bound;
            }
        };
    }

    /**
     * For each key, its shared Source, or null when the text is new to the JVM (then it is remembered, and
     * the next runtime that asks gets a Source, of the text {@code wrapper} makes). One lock for the whole list:
     * callers ask for thousands.
     */
    static synchronized Source[] sources(List<CheckedBodies.Key> keys, Function<CheckedBodies.Key, String> wrapper) {
        Source[] found = new Source[keys.size()];
        for (int i = 0; i < found.length; i++) {
            CheckedBodies.Key key = keys.get(i);
            Source source = SOURCES.get(key);
            if (source == null && SEEN.remove(key) != null) {
                source = Source.newBuilder("js", wrapper.apply(key),
                        NAME_PREFIX + (++names)).buildLiteral();
                SOURCES.put(key, source);
            }
            if (source == null) SEEN.put(key, Boolean.TRUE);
            found[i] = source;
        }
        return found;
    }
}
