package org.reknit.golden;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.PrintWriter;
import java.io.StringWriter;
import java.util.ArrayList;
import java.util.List;
import java.util.stream.Stream;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.MethodSource;
import org.reknit.cli.Main;

/**
 * Whole runs of {@code reknit run} in-process (org.reknit.cli.Main), text trace and JSON report, compared
 * with golden files after normalising timings. The door with repair is the paper's Figure 2: the spliced
 * steps are marked {@code + ... (repair 1)}.
 */
class GoldenRunTest {
    /** name of the goldens, model, scenario, extra options, expected exit code. */
    static Stream<Arguments> runs() {
        return Stream.of(
                Arguments.of("door", "door.xml", "door.scenario.json", List.of(), 0),
                Arguments.of("door-no-repair", "door.xml", "door.scenario.json", List.of("--no-repair"), 1),
                Arguments.of("lift", "lift.xml", "lift.scenario.json", List.of(), 0),
                Arguments.of("tea", "tea.xml", "tea.scenario.json", List.of(), 0),
                Arguments.of("rooms", "rooms.xml", "rooms.scenario.json", List.of(), 0),
                Arguments.of("gate", "gate.xml", "gate.scenario.json", List.of(), 0),
                Arguments.of("door-gusty", "door.xml", "door-gusty.scenario.json", List.of(), 1),
                Arguments.of("plain", "plain.xml", "plain.scenario.json", List.of(), 1),
                Arguments.of("printer", "printer.xml", "printer.scenario.json", List.of(), 0),
                Arguments.of("door-nested", "door.xml", "door-nested.scenario.json", List.of(), 0),
                Arguments.of("door-nested-bounded", "door.xml", "door-nested-bounded.scenario.json", List.of(), 1));
    }

    @ParameterizedTest(name = "{0}")
    @MethodSource("runs")
    void textTrace(String name, String model, String scenario, List<String> extra, int exit) {
        Golden.check(name + ".txt", Golden.normaliseText(run(model, scenario, extra, false, exit)));
    }

    @ParameterizedTest(name = "{0}")
    @MethodSource("runs")
    void jsonReport(String name, String model, String scenario, List<String> extra, int exit) {
        Golden.check(name + ".json", Golden.normaliseJson(run(model, scenario, extra, true, exit)));
    }

    /** The door's text golden is the paper's Figure 2; checked here directly so a regenerated golden cannot hide its loss. */
    @Test
    void theDoorGoldenShowsTheSplicedStepsAndTheNoRepairOneEndsAtWalkthrough() throws Exception {
        String door = java.nio.file.Files.readString(Golden.DIR.resolve("door.txt"));
        assertTrue(door.contains("|   |-- + unlock(door1) (repair 1)          done"), door);
        assertTrue(door.contains("|   |-- + open(door1) (repair 1)            done"), door);
        assertTrue(door.contains("outcome: succeeded"), door);
        String off = java.nio.file.Files.readString(Golden.DIR.resolve("door-no-repair.txt"));
        assertTrue(off.contains("outcome: unrepaired"), off);
        assertTrue(off.contains("breakdown at Transport/navigate/walkthrough"), off);
        assertTrue(off.contains("repair is switched off"), off);
    }

    private static String run(String model, String scenario, List<String> extra, boolean json, int exit) {
        List<String> args = new ArrayList<>(List.of("run", "models/" + model, "--scenario", "models/" + scenario));
        args.addAll(extra);
        if (json) args.add("--json");
        StringWriter out = new StringWriter();
        StringWriter err = new StringWriter();
        int code = Main.run(args.toArray(String[]::new), new PrintWriter(out), new PrintWriter(err));
        assertEquals("", err.toString(), "stderr of reknit " + String.join(" ", args));
        assertEquals(exit, code, () -> "exit code of reknit " + String.join(" ", args) + "\n" + out);
        return out.toString();
    }
}
