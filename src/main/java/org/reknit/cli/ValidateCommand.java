package org.reknit.cli;

import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.Callable;
import org.reknit.model.load.LoadResult;
import picocli.CommandLine.Command;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;
import org.reknit.api.ModelValidation;

/** {@code reknit validate MODEL.xml...}: exit 0 when the models are valid, 2 otherwise. */
@Command(name = "validate", mixinStandardHelpOptions = true,
        description = {"Check task models: XML schema, references across the models, bindings, requires,",
                "the symbolic layer and JavaScript syntax. Models are loaded together, in the order given:",
                "load a model before the ones that refer to it (e.g. disco/Disco.xml first)."},
        exitCodeListHeading = "%nExit codes:%n",
        exitCodeList = {"0:the models are valid (warnings allowed)", "2:a model is invalid or unreadable, or bad usage"})
public final class ValidateCommand implements Callable<Integer> {
    @Parameters(arity = "1..*", paramLabel = "MODEL.xml", description = "model files, loaded in this order")
    List<Path> files;

    @Option(names = "--json", description = "print the diagnostics as a JSON array of {file, line, column, severity, message}")
    boolean json;

    @Option(names = "--no-script-check", description = "skip the JavaScript syntax pass")
    boolean noScriptCheck;

    @Spec
    CommandSpec spec;

    @Override
    public Integer call() {
        ModelValidation validation = noScriptCheck ? new ModelValidation(null) : new ModelValidation(ScriptCheckerInAdvance::take);
        LoadResult result = validation.validate(files);
        PrintWriter out = spec.commandLine().getOut();
        if (json) {
            DiagnosticPrinter.printJson(result.diagnostics(), out);
        } else {
            DiagnosticPrinter.printText(result.diagnostics(), out);
            out.println(summary(result));
        }
        out.flush();
        return result.ok() ? ExitCodes.OK : ExitCodes.BAD_INPUT;
    }

    private String summary(LoadResult r) {
        int errors = r.errors().size();
        int warnings = r.warnings().size();
        String files = plural(this.files.size(), "file");
        if (errors == 0) {
            return "valid: " + files + (warnings == 0 ? "" : ", " + plural(warnings, "warning"));
        }
        return "invalid: " + plural(errors, "error") + (warnings == 0 ? "" : ", " + plural(warnings, "warning"))
                + " in " + files;
    }

    private static String plural(int n, String word) {
        return n + " " + word + (n == 1 ? "" : "s");
    }
}
