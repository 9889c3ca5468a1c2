package org.reknit.experiment;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.StringReader;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import javax.xml.parsers.DocumentBuilderFactory;
import org.graalvm.polyglot.Context;
import org.graalvm.polyglot.Engine;
import org.graalvm.polyglot.Source;
import org.graalvm.polyglot.Value;
import org.w3c.dom.Document;
import org.w3c.dom.Element;
import org.w3c.dom.Node;
import org.xml.sax.InputSource;

/**
 * An independent stand-in for the engine, only good enough for generated models: it reads the XML with
 * the JDK parser, runs the JavaScript with a bare GraalJS context and walks the tree depth-first,
 * taking the first recipe whose applicability is not false. It reports the first breakdown, and whether
 * Disco would instead have retried another recipe (which would make the intended breakdown disappear).
 */
final class WorldSimulator implements AutoCloseable {
    private static final Engine ENGINE = Engine.newBuilder("js").option("engine.WarnInterpreterOnly", "false").build();

    record Result(TrialBreakdown kind, String task, boolean discoWouldRetry, List<String> executed) { }

    private final Map<String, Element> tasks = new HashMap<>();
    private final Context js = Context.newBuilder("js").engine(ENGINE).build();
    private final List<JsonNode> events = new ArrayList<>();
    private final List<String> executed = new ArrayList<>();
    private final List<Decided> path = new ArrayList<>();
    private final String goal;
    private final Map<String, Source> sources = new HashMap<>();

    private record Decided(Element task, Element takenRecipe) { }

    WorldSimulator(String xml, String scenarioJson) throws Exception {
        DocumentBuilderFactory factory = DocumentBuilderFactory.newInstance();
        factory.setNamespaceAware(true);
        Document doc = factory.newDocumentBuilder().parse(new InputSource(new StringReader(xml)));
        for (Element e : children(doc.getDocumentElement(), "task")) tasks.put(e.getAttribute("id"), e);
        for (Element s : children(doc.getDocumentElement(), "script")) {
            if ("true".equals(s.getAttribute("init"))) js.eval("js", s.getTextContent());
        }
        JsonNode scenario = new ObjectMapper().readTree(scenarioJson);
        goal = scenario.get("goal").asText();
        scenario.get("events").forEach(events::add);
    }

    Result run() {
        Result r = run(tasks.get(goal));
        return r == null ? new Result(TrialBreakdown.NONE, null, false, List.copyOf(executed)) : r;
    }

    boolean fact(String name) {
        return eval("world." + name).asBoolean();
    }

    /** The same text is parsed once: GraalJS caches by {@link Source} instance. */
    private Value eval(String text) {
        return js.eval(sources.computeIfAbsent(text, t -> Source.create("js", t)));
    }

    private Result run(Element task) {
        String id = task.getAttribute("id");
        fire("before", id);
        List<Element> recipes = children(task, "subtasks");
        if (!recipes.isEmpty()) {
            Element taken = null;
            for (Element r : recipes) {
                if (!isFalse(first(r, "applicable"))) {
                    taken = r;
                    break;
                }
            }
            if (taken == null) return breakdown(TrialBreakdown.APPLICABILITY, id, false);
            path.add(new Decided(task, taken));
            for (Element step : children(taken, "step")) {
                Result r = run(tasks.get(step.getAttribute("task")));
                if (r != null) return r;
            }
            path.remove(path.size() - 1);
            return null;
        }
        if (isFalse(first(task, "precondition"))) return breakdown(TrialBreakdown.PRECONDITION, id, false);
        // Like the engine: an atStep event that fired makes it check the precondition once more.
        if (fire("atStep", String.valueOf(executed.size() + 1))
                && isFalse(first(task, "precondition"))) return breakdown(TrialBreakdown.PRECONDITION, id, false);
        executed.add(id);
        for (Element s : children(task, "script")) eval(s.getTextContent());
        if (isFalse(first(task, "postcondition"))) return breakdown(TrialBreakdown.POSTCONDITION, id, anyRetry());
        return null;
    }

    private Result breakdown(TrialBreakdown kind, String task, boolean retry) {
        return new Result(kind, task, retry, List.copyOf(executed));
    }

    /** A failed primitive makes Disco retry an ancestor that has another recipe not false now. */
    private boolean anyRetry() {
        for (Decided d : path) {
            for (Element r : children(d.task, "subtasks")) {
                if (r != d.takenRecipe && !isFalse(first(r, "applicable"))) return true;
            }
        }
        return false;
    }

    private boolean fire(String key, String value) {
        boolean fired = false;
        for (JsonNode e : events) {
            if (e.has(key) && e.get(key).asText().equals(value)) {
                js.eval("js", e.get("script").asText());
                fired = true;
            }
        }
        return fired;
    }

    private boolean isFalse(Element condition) {
        if (condition == null || condition.getTextContent().isBlank()) return false;
        Value v = eval("(" + condition.getTextContent() + ")");
        if (!v.isBoolean()) throw new IllegalStateException("condition is not boolean: " + condition.getTextContent());
        return !v.asBoolean();
    }

    static List<Element> children(Node parent, String local) {
        List<Element> out = new ArrayList<>();
        for (Node n = parent.getFirstChild(); n != null; n = n.getNextSibling()) {
            if (n instanceof Element e && local.equals(e.getLocalName())
                    && ModelXmlWriter.CEA_NAMESPACE.equals(e.getNamespaceURI())) out.add(e);
        }
        return out;
    }

    private static Element first(Node parent, String local) {
        List<Element> all = children(parent, local);
        return all.isEmpty() ? null : all.get(0);
    }

    @Override
    public void close() {
        js.close();
    }
}
