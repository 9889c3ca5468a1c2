package org.reknit.cli;

import java.util.ArrayList;
import java.util.List;
import picocli.CommandLine;

/**
 * The subcommands of {@code reknit}, in the order its usage lists them. picocli reads every registered
 * command's annotations by reflection when the command line is built, which was a fifth of a short run; a
 * command line that names its subcommand therefore gets that one only, and parses, prints and fails exactly as
 * the whole tree would, since a subcommand's own options and messages do not depend on its siblings.
 */
final class Subcommands {
    /** In usage order. */
    private static final List<String> NAMES = List.of("help", "validate", "run", "resume", "experiment", "plot",
            "console", "merge", "assist", "completion");

    /** Commands that describe the others (help, the completion script) need the whole tree. */
    private static final List<String> NEED_ALL = List.of("help", "completion");

    private Subcommands() {
    }

    /**
     * A new instance of the named command. A switch, not a table of constructor references: resolving a
     * reference loads its class, and verifying that loads what its code catches and stores (Jackson, for one).
     */
    private static Object make(String name) {
        return switch (name) {
            case "help" -> new CommandLine.HelpCommand();
            case "validate" -> new ValidateCommand();
            case "run" -> new RunCommand();
            case "resume" -> new ResumeCommand();
            case "experiment" -> new ExperimentCommand();
            case "plot" -> new PlotCommand();
            case "console" -> new ConsoleCommand();
            case "merge" -> new MergeCommand();
            case "assist" -> new AssistCommand();
            case "completion" -> new CompletionCommand();
            default -> throw new IllegalArgumentException("no command " + name);
        };
    }

    /** Every subcommand, new instances. */
    static List<Object> all() {
        List<Object> all = new ArrayList<>();
        for (String name : NAMES) all.add(make(name));
        return all;
    }

    /**
     * What a command line needs: the subcommand its first word names; all of them when the first word is an
     * option, a mistake (whose suggestions come from all names), or a command that describes the others.
     */
    static List<Object> neededFor(String[] args) {
        if (args.length == 0 || NEED_ALL.contains(args[0]) || !NAMES.contains(args[0])) return all();
        return List.of(make(args[0]));
    }

    /** The names, in usage order (for the test that keeps them equal to the commands' own). */
    static List<String> names() {
        return NAMES;
    }
}
