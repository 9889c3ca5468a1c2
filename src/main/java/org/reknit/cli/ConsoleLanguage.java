package org.reknit.cli;

import java.io.PrintStream;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

import org.reknit.interaction.Interaction;
import org.reknit.interaction.InteractionException;
import org.reknit.interaction.Reply;
import org.reknit.interaction.InteractionOptions;
import org.reknit.interaction.InteractionSnapshot;
import org.reknit.interaction.InteractionEvents;
import org.reknit.interaction.Turn;
import org.reknit.model.Diagnostic;
import org.reknit.model.TaskClass;
import org.reknit.model.TaskModel;
import org.reknit.model.load.LoadResult;
import org.reknit.model.load.ModelDigest;
import org.reknit.model.load.ModelLoader;
import org.reknit.script.ScriptFailure;
import org.reknit.view.TreePictures;

/**
 * CETask's console language over an {@link Interaction}: one command a line, answers indented four
 * spaces, the status tree flush left. Values after {@code /} are JavaScript expressions for the declared
 * inputs, then outputs, then {@code external}, then {@code success}; an empty field ({@code / /}) skips a slot.
 */
final class ConsoleLanguage {
    static final String PROMPT = "CE> ";
    private static final String INDENT = "    ";

    private final PrintStream out;
    private final InteractionOptions options;
    /** Where {@code load} resolves relative file names (the working directory on the command line). */
    private final Path base;
    private final List<Path> loaded = new ArrayList<>();
    private Interaction interaction;
    private boolean verbose;

    ConsoleLanguage(PrintStream out, InteractionOptions options, Path base) {
        this.out = out;
        // The console offers `save` at every turn.
        this.options = options.withSnapshots(true);
        this.base = base;
        this.interaction = open(new LoadResult(List.of(), List.of(), new org.reknit.model.ModelSet(List.of())));
    }

    void welcome() {
        out.println(INDENT + "# Reknit console (CETask's Guide language)");
        out.println(INDENT + "Welcome to CE Task Engine! (Type 'help' for command list)");
    }

    /** Runs one line; false after {@code quit}. */
    boolean line(String raw) {
        String line = raw.strip();
        if (line.isEmpty() || line.startsWith("#")) return true;
        int space = indexOfSpace(line);
        String command = (space < 0 ? line : line.substring(0, space)).toLowerCase(java.util.Locale.ROOT);
        String args = space < 0 ? "" : line.substring(space).strip();
        try {
            switch (command) {
                case "quit" -> {
                    say("Goodbye.");
                    return false;
                }
                case "load" -> load(args);
                case "task" -> task(args);
                case "done" -> replies(interaction.done(name(args), values(args, true)));
                case "execute" -> replies(interaction.execute(name(args), values(args, true)));
                case "next" -> replies(interaction.next());
                case "yes" -> replies(interaction.yes());
                case "no" -> replies(interaction.no());
                case "by" -> replies(interaction.by(args));
                case "status" -> {
                    if (args.isEmpty()) status();
                    else picture(args);
                }
                case "eval" -> say("# Returned '" + interaction.text(interaction.eval(args)) + "'");
                case "clear" -> interaction.clear();
                case "verbose" -> {
                    verbose = args.isEmpty() || Boolean.parseBoolean(args);
                    interaction.setVerbose(verbose);
                }
                case "save" -> save(args);
                case "resume" -> resume(args);
                case "help" -> help();
                default -> say("Invalid command. Type 'help' for commands.");
            }
        } catch (InteractionException | ScriptFailure e) {
            out.println("WARNING: " + e.getMessage());
        }
        out.flush();
        return true;
    }

    private static int indexOfSpace(String s) {
        for (int i = 0; i < s.length(); i++) if (Character.isWhitespace(s.charAt(i))) return i;
        return -1;
    }

    private void task(String args) {
        if (args.startsWith("/")) {
            if (interaction.proposed() == null) {
                out.println("WARNING: Missing task argument (and no focus).");
                return;
            }
            replies(interaction.answer(values(interaction.proposed().task(), args, true)));
        } else {
            String name = name(args);
            if (name == null) return;
            replies(interaction.task(name, values(args, true)));
        }
    }

    /** The task id before the first '/', or null (the proposed task). */
    private static String name(String args) {
        List<String> fields = fields(args);
        if (args.startsWith("/") || fields.isEmpty()) return null;
        String[] words = fields.get(0).strip().split("\\s+");
        return words[0].isEmpty() ? null : words[0];
    }

    private Map<String, Object> values(String args, boolean withSuccess) {
        String name = name(args);
        TaskClass task = name != null ? interaction.taskNamed(name)
                : interaction.proposed() == null ? null : interaction.proposed().task();
        return task == null ? Map.of() : values(task, args, withSuccess);
    }

    private static Map<String, Object> values(TaskClass task, String args, boolean withSuccess) {
        List<String> fields = fields(args);
        if (!args.startsWith("/") && !fields.isEmpty()) fields.remove(0);
        List<String> slots = Interaction.slotOrder(task);
        if (!withSuccess) slots = slots.subList(0, slots.size() - 1);
        Map<String, Object> values = new LinkedHashMap<>();
        for (int i = 0; i < fields.size() && i < slots.size(); i++) {
            String expr = fields.get(i).strip();
            if (!expr.isEmpty()) values.put(slots.get(i), new Interaction.Js(expr));
        }
        return values;
    }

    /** The fields between slashes, as java.util.StringTokenizer gives them: empty ones ("//") are skipped. */
    private static List<String> fields(String args) {
        List<String> out = new ArrayList<>();
        for (String f : args.split("/", -1)) if (!f.isEmpty()) out.add(f);
        return out;
    }

    /** The replies were printed as they were given (see {@link #open}); a turn's result adds nothing. */
    private void replies(Turn turn) {
    }

    /**
     * Replies are printed from the event stream as they are given, so they interleave with what the model's
     * scripts print (CETask says "Ok." before the accepted task's script runs).
     */
    private Interaction open(LoadResult models) {
        return subscribed(Interaction.open(models, options));
    }

    private Interaction subscribed(Interaction i) {
        i.subscribe(event -> {
            if (event instanceof InteractionEvents.ReplyGiven r) {
                out.println(r.reply() instanceof Reply.Warning ? "WARNING: " + r.text() : INDENT + r.text());
                out.flush();
            }
        });
        return i;
    }

    private void status() {
        String tree = interaction.status();
        if (tree.isEmpty()) say("No current tasks.");
        else out.print(tree);
    }

    /** {@code status FILE}: the tree as a picture ({@code .svg}, {@code .dot}, {@code .html}), not as text. */
    private void picture(String args) {
        Path file = base.resolve(args);
        TreePictures.Format format = TreePictures.formatOf(file);
        if (format == null) {
            out.println("WARNING: status " + args + ": " + TreePictures.NAMES);
        } else if (interaction.tops().isEmpty()) {
            say("No current tasks.");
        } else {
            try {
                TreePictures.write(file, TreePictures.status(interaction, format));
                say("# Drew the tree in " + args);
            } catch (java.io.IOException e) {
                out.println("WARNING: cannot write " + args + ": " + e.getMessage());
            }
        }
    }

    private void load(String args) {
        Path file = base.resolve(args);
        List<Path> files = new ArrayList<>(loaded);
        files.add(file);
        LoadResult result = new ModelLoader().load(files);
        if (!result.ok()) {
            for (Diagnostic d : result.errors()) out.println("WARNING: " + d);
            return;
        }
        // As CETask: the model joins the running session; the tasks, the focus and the global scope stay.
        interaction.load(result);
        loaded.add(file);
        if (verbose) {
            TaskModel m = result.models().get(result.models().size() - 1);
            say("# Parsed and validated " + m.about());
        }
    }

    /** {@code save FILE}: the dialogue as a snapshot, to go on with later ({@code resume FILE}), here or elsewhere. */
    private void save(String args) {
        if (args.isEmpty()) {
            out.println("WARNING: save <file>: name the file to write");
            return;
        }
        snapshot().write(base.resolve(args));
        say("# Saved the dialogue in " + args);
    }

    /** {@code resume FILE}: the saved dialogue replaces this one; its models are loaded from the files it names. */
    private void resume(String args) {
        if (args.isEmpty()) {
            out.println("WARNING: resume <file>: name the file to read");
            return;
        }
        restore(InteractionSnapshot.read(base.resolve(args)));
        say("# Resumed the dialogue of " + args);
    }

    /** The dialogue's snapshot (the console keeps nothing else: its model files are named in it). */
    InteractionSnapshot snapshot() {
        return interaction.snapshot();
    }

    /** Goes on from a snapshot: the models it names are loaded again, and this console's dialogue is replaced. */
    void restore(InteractionSnapshot snapshot) {
        List<Path> files = new ArrayList<>();
        for (ModelDigest m : snapshot.models()) files.add(base.resolve(m.file()));
        LoadResult result = new ModelLoader().load(files);
        if (!result.ok()) {
            for (Diagnostic d : result.errors()) out.println("WARNING: " + d);
            return;
        }
        Interaction restored = subscribed(Interaction.restore(result, snapshot, options));
        interaction.close();
        interaction = restored;
        loaded.clear();
        loaded.addAll(files);
        verbose = restored.verbose();
    }

    /** Loads the models named on the command line, as {@code load} would. */
    void loadAll(List<Path> files) {
        for (Path f : files) load(f.toString());
    }

    private void help() {
        out.println(INDENT + "load <file>         - load a task model (XML, with its .properties beside it)");
        out.println(INDENT + "task <id> [ / <value> ]*");
        out.println(INDENT + "                    - start (or focus on) a task; values for inputs, outputs, external");
        out.println(INDENT + "task / <value>*     - give the values asked for (\"What is the ...?\")");
        out.println(INDENT + "next                - tell me what to do next");
        out.println(INDENT + "by <id>             - choose the recipe (decomposition) of the current task");
        out.println(INDENT + "done [<id>] [ / <value> ]* [ / / <success>]");
        out.println(INDENT + "                    - I have done this task (default: the one suggested)");
        out.println(INDENT + "execute [<id>] [ / <value> ]*");
        out.println(INDENT + "                    - like 'done', but runs the task's script first");
        out.println(INDENT + "yes / no            - accept / reject the proposal");
        out.println(INDENT + "status              - print the task tree");
        out.println(INDENT + "status <file>       - draw it in <file>.svg, .dot (Graphviz) or .html");
        out.println(INDENT + "eval <javascript>   - evaluate JavaScript in the global scope");
        out.println(INDENT + "clear               - forget all tasks (the models stay loaded)");
        out.println(INDENT + "verbose [<boolean>] - verbose output on/off (default on)");
        out.println(INDENT + "save <file>         - keep the dialogue in a file (a snapshot)");
        out.println(INDENT + "resume <file>       - go on with a dialogue saved in a file");
        out.println(INDENT + "quit                - quit");
        out.println(INDENT + "help                - show this message");
    }

    private void say(String text) {
        out.println(INDENT + text);
    }

    void close() {
        interaction.close();
    }
}
