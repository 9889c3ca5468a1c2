package org.reknit.assist;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.io.Writer;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardOpenOption;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

import com.fasterxml.jackson.databind.ObjectMapper;

import org.reknit.engine.EngineEvents;
import org.reknit.engine.Node;
import org.reknit.model.Condition;
import org.reknit.model.Slot;
import org.reknit.model.TaskClass;
import org.reknit.model.World;
import org.reknit.repair.RepairEvents;
import org.reknit.api.Session;
import org.reknit.script.ScriptRuntime;
import org.reknit.symbolic.GroundAtom;
import org.reknit.world.StateReader;
import org.reknit.world.WorldSnapshot;
import org.reknit.trace.EventListener;
import org.reknit.trace.TraceEvent;

/**
 * {@code reknit run --journal FILE}: a listener on a run's event stream that appends one JSON line per
 * breakdown to a file, across runs, for {@code reknit assist --history}. It reads the world itself at the
 * breakdown (so the state and objects are there even when repair is off) and changes nothing in the run.
 */
public final class BreakdownJournal implements EventListener, AutoCloseable {
    private static final ObjectMapper JSON = new ObjectMapper();

    private final Session session;
    private final StateReader reader;
    private final String model;
    private final String scenario;
    private final Writer out;
    private Pending pending;

    private static final class Pending {
        EngineEvents.BreakdownDetected breakdown;
        String javascript;
        String twin;
        Map<String, String> slots = new LinkedHashMap<>();
        List<String> state = List.of();
        Map<String, List<String>> objects = Map.of();
        final List<JournalEntry.AskedGoal> candidates = new ArrayList<>();
    }

    /** Appends to {@code file} (made if missing). */
    public BreakdownJournal(Session session, World world, String model, String scenario, Path file) throws IOException {
        this.session = session;
        this.reader = world == null ? null : new StateReader(world, session.engine().runtime());
        this.model = model;
        this.scenario = scenario;
        this.out = Files.newBufferedWriter(file, StandardCharsets.UTF_8, StandardOpenOption.CREATE, StandardOpenOption.APPEND);
    }

    @Override
    public void on(TraceEvent event) {
        if (event instanceof EngineEvents.BreakdownDetected b) {
            flush(false, List.of(), null, "the run went on without a repair decision");
            pending = started(b);
        } else if (pending != null && event instanceof RepairEvents.PlannerCalled c) {
            pending.candidates.add(new JournalEntry.AskedGoal(c.kind().name().toLowerCase(), c.task(), c.goal(), c.distance(),
                    c.status() == null ? "not-asked" : c.status().name().toLowerCase()));
        } else if (pending != null && event instanceof RepairEvents.Spliced s) {
            flush(true, s.plan(), null, null);
        } else if (pending != null && event instanceof RepairEvents.RepairFailed f) {
            flush(false, List.of(), f.why().name().toLowerCase(), f.reason());
        }
    }

    private Pending started(EngineEvents.BreakdownDetected b) {
        Pending p = new Pending();
        p.breakdown = b;
        Node node = TreePaths.find(session.engine().goal(), b.node().path());
        if (node != null) {
            TaskClass t = node.task();
            Condition c = ConditionSite.broken(session.engine().models(), t, Condition.Kind.valueOf(b.kind().name()));
            if (c != null) {
                p.javascript = c.script() == null ? "" : c.script().strip();
                p.twin = c.symbolic() == null ? null : c.symbolic().toString();
            }
            if (reader != null) {
                WorldSnapshot snap = reader.read();
                List<String> atoms = new ArrayList<>();
                for (GroundAtom a : snap.state()) atoms.add(a.toString());
                p.state = atoms;
                p.objects = snap.objectsByType();
                ScriptRuntime rt = session.engine().runtime();
                for (Slot s : t.inputs()) {
                    Object v = rt.get(node.self(), s.name());
                    p.slots.put(s.name(), rt.isUndefined(v) ? null : snap.symbolOf(v));
                }
            }
        }
        return p;
    }


    private void flush(boolean repaired, List<String> plan, String why, String reason) {
        if (pending == null) return;
        EngineEvents.BreakdownDetected b = pending.breakdown;
        JournalEntry e = new JournalEntry(model, scenario, b.kind().name().toLowerCase(), b.node().task(), b.node().path(), b.detail(),
                pending.javascript, pending.twin, pending.slots, pending.state, pending.objects, pending.candidates, repaired, plan,
                why, reason);
        pending = null;
        try {
            out.write(JSON.writeValueAsString(e));
            out.write('\n');
            out.flush();
        } catch (IOException x) {
            throw new UncheckedIOException("the journal could not be written", x);
        }
    }


    /** Writes a breakdown still waiting for its decision, and closes the file. */
    @Override
    public void close() throws IOException {
        flush(false, List.of(), null, "the run ended before a repair decision");
        out.close();
    }

    /** Reads a journal: one entry per non-empty line. */
    public static List<JournalEntry> read(Path file) throws IOException {
        List<JournalEntry> out = new ArrayList<>();
        int line = 0;
        for (String l : Files.readAllLines(file, StandardCharsets.UTF_8)) {
            line++;
            if (l.isBlank()) continue;
            try {
                out.add(JSON.readValue(l, JournalEntry.class));
            } catch (com.fasterxml.jackson.core.JsonProcessingException x) {
                throw new IllegalArgumentException(file + ":" + line + ": not a journal entry: " + x.getOriginalMessage());
            }
        }
        return out;
    }
}
