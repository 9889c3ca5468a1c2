package org.reknit.cli;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.function.Supplier;
import picocli.CommandLine;

/**
 * The subcommands of {@code reknit}, in the order its usage lists them. picocli reads every registered
 * command's annotations by reflection when the command line is built, which was a fifth of a short run; a
 * command line that names its subcommand therefore gets that one only, and parses, prints and fails exactly as
 * the whole tree would, since a subcommand's own options and messages do not depend on its siblings.
 */
final class Subcommands {
    private static final Map<String, Supplier<Object>> BY_NAME = new LinkedHashMap<>();

    static {
        BY_NAME.put("help", CommandLine.HelpCommand::new);
        BY_NAME.put("validate", ValidateCommand::new);
        BY_NAME.put("run", RunCommand::new);
        BY_NAME.put("resume", ResumeCommand::new);
        BY_NAME.put("experiment", ExperimentCommand::new);
        BY_NAME.put("plot", PlotCommand::new);
        BY_NAME.put("console", ConsoleCommand::new);
        BY_NAME.put("merge", MergeCommand::new);
        BY_NAME.put("assist", AssistCommand::new);
        BY_NAME.put("completion", CompletionCommand::new);
    }

    /** Commands that describe the others (help, the completion script) need the whole tree. */
    private static final List<String> NEED_ALL = List.of("help", "completion");

    private Subcommands() {
    }

    /** Every subcommand, new instances. */
    static List<Object> all() {
        List<Object> all = new ArrayList<>();
        BY_NAME.values().forEach(make -> all.add(make.get()));
        return all;
    }

    /**
     * What a command line needs: the subcommand its first word names; all of them when the first word is an
     * option, a mistake (whose suggestions come from all names), or a command that describes the others.
     */
    static List<Object> neededFor(String[] args) {
        if (args.length == 0 || NEED_ALL.contains(args[0]) || !BY_NAME.containsKey(args[0])) return all();
        return List.of(BY_NAME.get(args[0]).get());
    }

    /** The names, in usage order (for the test that keeps them equal to the commands' own). */
    static List<String> names() {
        return List.copyOf(BY_NAME.keySet());
    }
}
