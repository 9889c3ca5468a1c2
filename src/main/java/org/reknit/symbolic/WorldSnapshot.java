package org.reknit.symbolic;

import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

/**
 * The symbolic world as read at one moment: the true ground atoms, the objects per type, and the link
 * between each object symbol and its JavaScript value (both ways) so goals can be grounded on slot
 * values and plans executed with real values.
 */
public final class WorldSnapshot {
    private final SymbolicState state;
    private final Map<String, List<String>> objectsByType;
    private final Map<String, Object> valueOf;
    private final List<String> problems;
    private final long micros;
    private final SymbolLookup lookup;

    /** Finds the symbol of a JS value: an object whose value is identical, else a primitive that stands for itself. */
    public interface SymbolLookup {
        String symbolOf(Object jsValue);
    }

    WorldSnapshot(SymbolicState state, Map<String, List<String>> objectsByType, Map<String, Object> valueOf,
                  List<String> problems, long micros, SymbolLookup lookup) {
        this.state = state;
        this.objectsByType = objectsByType;
        this.valueOf = new LinkedHashMap<>(valueOf);
        this.problems = List.copyOf(problems);
        this.micros = micros;
        this.lookup = lookup;
    }

    public SymbolicState state() { return state; }

    public Map<String, List<String>> objectsByType() { return objectsByType; }

    /** The JS value of an object symbol, or null if the symbol names no object. */
    public Object valueOf(String symbol) { return valueOf.get(symbol); }

    public String symbolOf(Object jsValue) { return lookup.symbolOf(jsValue); }

    /** Probes that failed while reading, one sentence each. */
    public List<String> problems() { return problems; }

    public long micros() { return micros; }
}
