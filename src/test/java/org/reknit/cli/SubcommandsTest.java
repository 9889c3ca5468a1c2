package org.reknit.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.PrintWriter;
import java.io.StringWriter;
import java.util.List;
import org.junit.jupiter.api.Test;
import picocli.CommandLine;

/** A command line that names its subcommand gets that one only; nothing the user sees may change. */
class SubcommandsTest {
    @Test
    void eachSubcommandIsRegisteredUnderItsOwnName() {
        for (String name : Subcommands.names()) {
            List<Object> only = Subcommands.neededFor(new String[] {name, "--help"});
            if (name.equals("help") || name.equals("completion")) {
                assertEquals(Subcommands.names().size(), only.size(), name + " describes the others: it needs all");
            } else {
                assertEquals(1, only.size(), name);
                assertEquals(name, new CommandLine(only.get(0)).getCommandName());
            }
        }
    }

    @Test
    void helpUsageAndMistakesReadTheSameWithOneSubcommandAsWithAll() {
        for (String name : Subcommands.names()) {
            for (String[] args : List.of(new String[] {name, "--help"}, new String[] {name, "--no-such-option"},
                    new String[] {name, "--version"})) {
                assertEquals(withAll(args), throughMain(args), String.join(" ", args));
            }
        }
    }

    @Test
    void theTopLevelUsageListsEveryCommand() {
        String usage = throughMain("--help");
        assertEquals(withAll("--help"), usage);
        for (String name : Subcommands.names()) assertTrue(usage.contains("\n  " + name + " "), name);
    }

    /** Exit code, stdout and stderr as Main.run gives them (the subcommands the arguments need). */
    private static String throughMain(String... args) {
        StringWriter out = new StringWriter();
        StringWriter err = new StringWriter();
        int code = Main.run(args, new PrintWriter(out, true), new PrintWriter(err, true));
        return code + "\n" + out + "\n" + err;
    }

    /** The same with the whole command tree. */
    private static String withAll(String... args) {
        StringWriter out = new StringWriter();
        StringWriter err = new StringWriter();
        int code = Main.commandLine(new PrintWriter(out, true), new PrintWriter(err, true)).execute(args);
        return code + "\n" + out + "\n" + err;
    }
}
