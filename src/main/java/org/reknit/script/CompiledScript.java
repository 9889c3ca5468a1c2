package org.reknit.script;

import java.util.List;

/**
 * A script compiled once into a function of the named parameters ({@code $this}, step variables...).
 * Opaque to callers: only the runtime that made it can call it.
 */
public interface CompiledScript {
    String source();

    List<String> parameters();

    ScriptMode mode();

    String origin();
}
