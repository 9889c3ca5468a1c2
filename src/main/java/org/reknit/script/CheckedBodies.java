package org.reknit.script;

import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

/**
 * Sources that passed both syntax checks of {@link GraalScriptRuntime#compile} (the wrapper parses, and the
 * body parses on its own, so it cannot close the wrapper early), remembered for the whole JVM: whether a
 * text parses depends only on the text, its mode, its parameters and the trust level (trusted contexts
 * accept Nashorn's syntax). Checking costs two parses, about as much as compiling; a program that loads
 * many models with the same conditions (the experiment harness, an embedding server) pays them once.
 * Least recently used entries go first; the bound keeps memory small.
 */
final class CheckedBodies {
    static final int MAX_ENTRIES = 50_000;

    record Key(boolean trusted, ScriptMode mode, List<String> parameters, String source) { }

    private static final Map<Key, Boolean> PASSED = new LinkedHashMap<>(1024, 0.75f, true) {
        @Override
        protected boolean removeEldestEntry(Map.Entry<Key, Boolean> eldest) {
            return size() > MAX_ENTRIES;
        }
    };

    private CheckedBodies() {
    }

    static synchronized boolean passed(Key key) {
        return PASSED.get(key) != null;
    }

    static synchronized void pass(Key key) {
        PASSED.put(key, Boolean.TRUE);
    }
}
