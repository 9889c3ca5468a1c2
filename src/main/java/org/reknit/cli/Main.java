package org.reknit.cli;

import java.io.PrintWriter;
import java.util.concurrent.Callable;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Spec;

/**
 * The {@code reknit} command. Users never see a stack trace: bad usage exits 2 with a message, an
 * unexpected exception is reported as a defect and exits 3.
 */
@Command(name = "reknit", mixinStandardHelpOptions = true, versionProvider = BuildVersion.class,
        description = "Executes CEA-2018 task models reactively and repairs breakdowns with a STRIPS planner.")
public final class Main implements Callable<Integer> {
    @Spec
    CommandSpec spec;

    @Override
    public Integer call() {
        PrintWriter err = spec.commandLine().getErr();
        err.println("reknit: missing command");
        spec.commandLine().usage(err);
        return ExitCodes.BAD_INPUT;
    }

    public static void main(String[] args) {
        var fast = FastStart.relaunchCommand(args)
                .flatMap(command -> FastStart.relaunch(command, FastStart.ownJar().map(FastStart::archiveFor).orElse(null)));
        if (fast.isPresent()) System.exit(fast.get());
        if (ScriptCheckerInAdvance.wanted(args)) ScriptCheckerInAdvance.start();
        System.exit(run(args, new PrintWriter(System.out, true), new PrintWriter(System.err, true)));
    }

    /** Runs the command line with the given output streams; returns the exit code. */
    public static int run(String[] args, PrintWriter out, PrintWriter err) {
        try {
            return commandLine(out, err, Subcommands.neededFor(args)).execute(args);
        } catch (Throwable t) { // picocli lets Errors through; they are defects too
            return reportDefect(t, err);
        } finally {
            out.flush();
            err.flush();
        }
    }

    /** The whole command tree. */
    static CommandLine commandLine(PrintWriter out, PrintWriter err) {
        return commandLine(out, err, Subcommands.all());
    }

    private static CommandLine commandLine(PrintWriter out, PrintWriter err, Iterable<Object> subcommands) {
        CommandLine cl = new CommandLine(new Main());
        // Before the settings below: picocli applies them to the subcommands present at the time.
        for (Object subcommand : subcommands) cl.addSubcommand(subcommand);
        cl.setOut(out);
        cl.setErr(err);
        cl.setParameterExceptionHandler((ex, args) -> {
            PrintWriter e = ex.getCommandLine().getErr();
            e.println("reknit: " + ex.getMessage());
            CommandLine.UnmatchedArgumentException.printSuggestions(ex, e);
            e.println("Try '" + ex.getCommandLine().getCommandSpec().qualifiedName() + " --help' for more information.");
            return ExitCodes.BAD_INPUT;
        });
        cl.setExecutionExceptionHandler((ex, commandLine, parseResult) -> reportDefect(ex, err));
        return cl;
    }

    private static int reportDefect(Throwable t, PrintWriter err) {
        err.println("reknit: internal error (a defect in reknit, please report it): " + t.getClass().getName()
                + (t.getMessage() == null ? "" : ": " + t.getMessage()));
        err.flush();
        return ExitCodes.INTERNAL_ERROR;
    }
}
