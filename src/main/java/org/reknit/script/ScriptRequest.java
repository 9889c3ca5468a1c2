package org.reknit.script;

import java.util.List;

/** A script to compile ahead of its first use: the arguments {@link ScriptRuntime#compile} will get. */
public record ScriptRequest(String source, ScriptMode mode, List<String> parameters, String origin) {
    public ScriptRequest {
        parameters = List.copyOf(parameters);
    }
}
