package org.reknit.script;

import org.graalvm.polyglot.Value;

/** For benchmarks: the JS function behind a compiled script, to call it without the runtime around it. */
public final class CompiledFunctions {
    private CompiledFunctions() {
    }

    public static Value function(CompiledScript script) {
        return ((GraalCompiledScript) script).function();
    }
}
