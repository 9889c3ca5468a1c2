package org.reknit.script;

import org.graalvm.polyglot.Context;
import org.graalvm.polyglot.Source;

/**
 * The context options are the sandbox (no host access, IO, threads, processes, environment);
 * this prelude only makes refusals legible. GraalJS, Nashorn and Disco models know globals such as
 * {@code Java}, {@code Packages}, {@code java}, {@code load}, {@code quit} and {@code engine}; each becomes
 * a getter that throws "the sandbox refused ..." so that a model written for a trusting engine gets a
 * message that says why, instead of "x is not a function". Assigning one (a model's own {@code var org})
 * replaces the getter with an ordinary global.
 */
final class SandboxPrelude {
    static final String REFUSAL_MARK = "the sandbox refused";

    private static final String SOURCE = """
            (function (g) {
              var refusals = {
                Java: 'Java classes', Packages: 'Java packages', java: 'Java packages', javax: 'Java packages',
                javafx: 'Java packages', com: 'Java packages', org: 'Java packages', edu: 'Java packages',
                net: 'Java packages', load: 'loading files', loadWithNewGlobal: 'loading files',
                read: 'reading files', readFile: 'reading files', readbuffer: 'reading files',
                readline: 'reading input', quit: 'exiting', exit: 'exiting', Polyglot: 'other languages',
                Graal: 'engine internals', engine: 'the script engine', context: 'the script context'
              };
              var names = Object.keys(refusals), defineProperty = Object.defineProperty, ErrorType = Error;
              names.forEach(function (name) {
                delete g[name];
                defineProperty(g, name, {
                  configurable: true, enumerable: false,
                  get: function () {
                    throw new ErrorType('%s `' + name + '` (' + refusals[name]
                        + '); run with --trust-scripts to allow Java and files');
                  },
                  set: function (v) {
                    defineProperty(g, name, { value: v, writable: true, configurable: true, enumerable: true });
                  }
                });
              });
            })(globalThis);
            """.formatted(REFUSAL_MARK);

    /** One Source for the JVM: the shared engine parses it once and every new context reuses that parse. */
    private static final Source PRELUDE = Source.newBuilder("js", SOURCE, "reknit-sandbox.js").internal(true).buildLiteral();

    private SandboxPrelude() {
    }

    static void install(Context context) {
        context.eval(PRELUDE);
    }
}
