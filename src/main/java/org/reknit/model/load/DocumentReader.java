package org.reknit.model.load;

import java.io.StringReader;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import javax.xml.stream.XMLInputFactory;
import javax.xml.stream.XMLStreamConstants;
import javax.xml.stream.XMLStreamException;
import javax.xml.stream.XMLStreamReader;
import org.reknit.model.Binding;
import org.reknit.model.Condition;
import org.reknit.model.Literal;
import org.reknit.model.Recipe;
import org.reknit.model.Script;
import org.reknit.model.Slot;
import org.reknit.model.SourceLocation;
import org.reknit.model.Step;
import org.reknit.model.SymbolicCondition;
import org.reknit.model.TaskClass;
import org.reknit.model.TaskModel;
import org.reknit.model.TaskRef;
import org.reknit.model.World;

/**
 * Reads one model document into a {@link TaskModel}. Structural problems (missing attributes, unknown
 * elements, wrong order) are left to the schema pass; this reports what only reading can find: not
 * well-formed XML, DOCTYPE, nesting depth, undeclared QName prefixes and symbolic syntax.
 */
final class DocumentReader {
    private static final Pattern BINDING_SLOT = Pattern.compile("\\$([^.\\s]+)\\.([^.\\s]+)");

    private final String file;
    private final Diagnostics diagnostics;
    private final LoaderLimits limits;
    private XmlCursor in;
    private String ns;
    private String about;

    DocumentReader(String file, Diagnostics diagnostics, LoaderLimits limits) {
        this.file = file;
        this.diagnostics = diagnostics;
        this.limits = limits;
    }

    /**
     * The model, or null when the file cannot be read as a task model at all. The schema check sees the
     * document as it is read.
     */
    TaskModel read(String text, Map<String, String> properties, SchemaFeed schema) {
        try {
            StartTagScan.check(text, file, limits);
            XMLStreamReader reader = factory().createXMLStreamReader(new StringReader(text));
            in = new XmlCursor(reader, file, limits, schema);
            in.toRoot();
            ns = reader.getNamespaceURI();
            if (!"taskModel".equals(reader.getLocalName()) || ns == null || !Namespaces.TASK_MODEL.contains(ns)) {
                diagnostics.error(in.here(), wrongRootMessage(reader.getLocalName(), ns));
                in.toEnd();
                return null;
            }
            TaskModel model = taskModel(properties);
            in.toEnd();
            return model;
        } catch (FatalModelProblem p) {
            diagnostics.error(p.location(), p.getMessage());
            return null;
        } catch (XMLStreamException | RuntimeException e) { // parsers throw unchecked exceptions on some garbage
            diagnostics.error(in == null ? new SourceLocation(file, 1, 1) : in.here(),
                    "the file cannot be read as XML: " + XmlMessages.clean(e.getMessage()));
            return null;
        }
    }

    /** The namespace of the root element, once read. */
    String namespace() {
        return ns;
    }

    private static final String JDK_MAX_ELEMENT_DEPTH = "jdk.xml.maxElementDepth";

    /**
     * The JDK's own parser, which the limits, the depth property and XmlMessages are written for. Named
     * directly: {@link XMLInputFactory#newFactory()} would search every jar of the class path for another one
     * at each load (none is there; the search cost 25 us a load warm, 150-500 us while the JVM warms up, a
     * tenth of loading a small model).
     */
    private static XMLInputFactory factory() {
        XMLInputFactory f = XMLInputFactory.newDefaultFactory();
        f.setProperty(XMLInputFactory.SUPPORT_DTD, false);
        f.setProperty(XMLInputFactory.IS_SUPPORTING_EXTERNAL_ENTITIES, false);
        f.setProperty(XMLInputFactory.IS_NAMESPACE_AWARE, true);
        f.setProperty(XMLInputFactory.IS_COALESCING, true);
        f.setProperty(XMLInputFactory.IS_REPLACING_ENTITY_REFERENCES, false);
        // Java 24+ limits element depth to 100 by default, under our own limit (LoaderLimits.maxDepth, which
        // XmlCursor enforces with a located message): without this, Java 25 refuses a 101-deep model first.
        f.setProperty(JDK_MAX_ELEMENT_DEPTH, 0);
        return f;
    }

    private static String wrongRootMessage(String local, String ns) {
        if (!"taskModel".equals(local)) {
            return "the root element is <" + local + ">, but a task model starts with <taskModel>";
        }
        return "<taskModel> is in namespace " + (ns == null || ns.isEmpty() ? "(none)" : "'" + ns + "'")
                + "; a task model must use '" + Namespaces.CEA_2018 + "' or '" + Namespaces.CEA_2018_EXT + "'";
    }

    private TaskModel taskModel(Map<String, String> properties) throws FatalModelProblem {
        about = orEmpty(in.attr("about"));
        List<TaskClass> tasks = new ArrayList<>();
        List<Recipe> recipes = new ArrayList<>();
        List<Script> scripts = new ArrayList<>();
        List<Script> inits = new ArrayList<>();
        Map<String, String> metadata = new LinkedHashMap<>();
        World world = null;
        while (nextChild()) {
            XMLStreamReader r = in.reader();
            String childNs = orEmpty(r.getNamespaceURI());
            String local = r.getLocalName();
            if (childNs.equals(ns)) {
                switch (local) {
                    case "task" -> {
                        countTask(tasks.size() + recipes.size());
                        tasks.add(task());
                    }
                    case "subtasks" -> {
                        countTask(tasks.size() + recipes.size());
                        recipes.add(recipe(null));
                    }
                    case "script" -> {
                        Script s = script(true);
                        (s.init() ? inits : scripts).add(s);
                    }
                    default -> in.skipElement();
                }
            } else if (Namespaces.DUBLIN_CORE.contains(childNs)) {
                metadata.put(local, in.text());
            } else if (Namespaces.SYMBOLIC.equals(childNs) && "world".equals(local)) {
                if (world != null) diagnostics.error(in.here(), "a model may have only one <s:world>");
                world = new WorldDeclarationReader(in, diagnostics).read();
            } else {
                in.skipElement();
            }
        }
        return new TaskModel(about, file, tasks, recipes, scripts, inits, world, metadata, properties);
    }

    private void countTask(int sofar) throws FatalModelProblem {
        if (sofar >= limits.maxTasks()) {
            throw new FatalModelProblem(in.here(), "the model has more than " + limits.maxTasks()
                    + " tasks and recipes (LoaderLimits.maxTasks); the file is not read further");
        }
    }

    /** Advances to the next child element of the current element; false at the parent's end. */
    private boolean nextChild() throws FatalModelProblem {
        while (true) {
            int e = in.next();
            if (e == XMLStreamConstants.START_ELEMENT) {
                checkSymbolicAttributes();
                return true;
            }
            if (e == XMLStreamConstants.END_ELEMENT) return false;
        }
    }

    /** The schema accepts any foreign attribute, so a misplaced or misspelt s:strips would pass unnoticed. */
    private void checkSymbolicAttributes() {
        XMLStreamReader r = in.reader();
        boolean condition = ns.equals(r.getNamespaceURI())
                && List.of("precondition", "postcondition", "applicable").contains(r.getLocalName());
        for (int i = 0; i < r.getAttributeCount(); i++) {
            if (!Namespaces.SYMBOLIC.equals(r.getAttributeNamespace(i))) continue;
            String name = r.getAttributeLocalName(i);
            if (condition && name.equals("strips")) continue;
            String what = "strips".equals(name)
                    ? "s:strips is only read on <precondition>, <postcondition> and <applicable>, not on <" + r.getLocalName() + ">"
                    : "unknown symbolic attribute s:" + name + " on <" + r.getLocalName() + ">"
                            + (condition ? new Suggestions().didYouMean(name, List.of("strips")) : "") + "; it is ignored";
            diagnostics.warning(in.here(), what);
        }
    }

    private TaskClass task() throws FatalModelProblem {
        SourceLocation at = in.here();
        TaskRef ref = new TaskRef(about, orEmpty(in.attr("id")));
        List<Slot> inputs = new ArrayList<>();
        List<Slot> outputs = new ArrayList<>();
        Condition pre = null;
        Condition post = null;
        List<Recipe> recipes = new ArrayList<>();
        List<Script> scripts = new ArrayList<>();
        List<Binding> bindings = new ArrayList<>();
        Map<String, String> metadata = new LinkedHashMap<>();
        while (nextChild()) {
            XMLStreamReader r = in.reader();
            String childNs = orEmpty(r.getNamespaceURI());
            if (Namespaces.DUBLIN_CORE.contains(childNs)) {
                metadata.put(r.getLocalName(), in.text());
                continue;
            }
            if (!childNs.equals(ns)) {
                in.skipElement();
                continue;
            }
            switch (r.getLocalName()) {
                case "input" -> {
                    inputs.add(new Slot(orEmpty(in.attr("name")), in.attr("type"), true, in.attr("modified"), in.here()));
                    in.skipElement();
                }
                case "output" -> {
                    outputs.add(new Slot(orEmpty(in.attr("name")), in.attr("type"), false, null, in.here()));
                    in.skipElement();
                }
                case "precondition" -> {
                    if (pre != null && extension()) diagnostics.error(in.here(), "task '" + ref.id() + "' has a second <precondition>");
                    pre = condition(Condition.Kind.PRECONDITION);
                }
                case "postcondition" -> {
                    if (post != null && extension()) diagnostics.error(in.here(), "task '" + ref.id() + "' has a second <postcondition>");
                    post = condition(Condition.Kind.POSTCONDITION);
                }
                case "subtasks" -> recipes.add(recipe(ref));
                case "script" -> scripts.add(script(false));
                case "binding" -> {
                    Binding b = binding();
                    if (b != null) bindings.add(b);
                }
                default -> in.skipElement();
            }
        }
        return new TaskClass(ref, inputs, outputs, pre, post, recipes, scripts, bindings, metadata, at);
    }

    /** The extension schema takes task children in any order, so some counts are checked here. */
    private boolean extension() {
        return Namespaces.CEA_2018_EXT.equals(ns);
    }

    private Condition condition(Condition.Kind kind) throws FatalModelProblem {
        SourceLocation at = in.here();
        boolean sufficient = "true".equals(in.attr("sufficient"));
        String strips = in.attr(Namespaces.SYMBOLIC, "strips");
        SymbolicCondition symbolic = strips == null ? null : symbolic(strips, at);
        String text = in.text();
        return new Condition(kind, text, symbolic, sufficient, at);
    }

    private SymbolicCondition symbolic(String strips, SourceLocation at) {
        try {
            List<Literal> literals = StripsParser.parseCondition(strips);
            return new SymbolicCondition(literals, strips, at);
        } catch (StripsSyntaxException e) {
            diagnostics.error(at, "s:strips=\"" + strips + "\" is not a valid symbolic condition: " + e.getMessage());
            return null;
        }
    }

    private Recipe recipe(TaskRef enclosing) throws FatalModelProblem {
        SourceLocation at = in.here();
        String id = orEmpty(in.attr("id"));
        TaskRef goal = enclosing != null ? enclosing : qname(in.attr("goal"), at);
        boolean ordered = !"false".equals(in.attr("ordered"));
        List<Step> steps = new ArrayList<>();
        Condition applicable = null;
        List<Binding> bindings = new ArrayList<>();
        while (nextChild()) {
            if (!orEmpty(in.reader().getNamespaceURI()).equals(ns)) {
                in.skipElement();
                continue;
            }
            switch (in.reader().getLocalName()) {
                case "step" -> {
                    steps.add(step());
                    in.skipElement();
                }
                case "applicable" -> applicable = condition(Condition.Kind.APPLICABILITY);
                case "binding" -> {
                    Binding b = binding();
                    if (b != null) bindings.add(b);
                }
                default -> in.skipElement();
            }
        }
        return new Recipe(id, goal, ordered, steps, applicable, bindings, at);
    }

    private Step step() {
        SourceLocation at = in.here();
        String name = orEmpty(in.attr("name"));
        String taskAttr = in.attr("task");
        TaskRef task = taskAttr == null ? null : qname(taskAttr, at);
        int min = nonNegative(in.attr("minOccurs"), 1);
        String maxText = in.attr("maxOccurs");
        int max;
        if ("unbounded".equals(maxText)) {
            max = Step.UNBOUNDED;
        } else {
            max = nonNegative(maxText, Math.max(1, min));
        }
        if (max != Step.UNBOUNDED && max < min) {
            diagnostics.error(at, "step '" + name + "' has minOccurs=" + min + " greater than maxOccurs=" + max);
        }
        String requires = in.attr("requires");
        List<String> req = requires == null || requires.isBlank() ? List.of() : Arrays.asList(requires.split("\\s+"));
        return new Step(name, task, min, max, req, at);
    }

    private static int nonNegative(String text, int fallback) {
        if (text == null) return fallback;
        try {
            int v = Integer.parseInt(text);
            return v < 0 ? fallback : v; // the schema reports the bad value
        } catch (NumberFormatException e) {
            return fallback;
        }
    }

    private Binding binding() throws FatalModelProblem {
        SourceLocation at = in.here();
        String slot = orEmpty(in.attr("slot"));
        String value = orEmpty(in.attr("value"));
        in.skipElement();
        Matcher m = BINDING_SLOT.matcher(slot);
        if (!m.matches()) {
            diagnostics.error(at, "binding slot=\"" + slot + "\" must be written $this.slot or $step.slot");
            return null;
        }
        return new Binding(m.group(1), m.group(2), value, at);
    }

    private Script script(boolean topLevel) throws FatalModelProblem {
        SourceLocation at = in.here();
        boolean init = topLevel && "true".equals(in.attr("init"));
        List<TaskRef> tasks = new ArrayList<>();
        String taskAttr = in.attr("task");
        if (taskAttr != null) {
            for (String name : taskAttr.split("\\s+")) {
                if (name.isEmpty()) continue;
                TaskRef ref = qname(name, at);
                if (ref != null) tasks.add(ref);
            }
        }
        String modelAttr = in.attr("model");
        List<String> models = modelAttr == null || modelAttr.isBlank() ? List.of() : Arrays.asList(modelAttr.split("\\s+"));
        String platform = in.attr("platform");
        String deviceType = in.attr("deviceType");
        String applicable = in.attr("applicable");
        String text = in.text();
        return new Script(text, init, tasks, models, platform, deviceType, applicable, at);
    }

    /** A QName written in an attribute: the prefix names a model by its about URI; none means this model. */
    private TaskRef qname(String text, SourceLocation at) {
        if (text == null || text.isEmpty()) return null;
        int colon = text.indexOf(':');
        if (colon < 0) return new TaskRef(about, text);
        String prefix = text.substring(0, colon);
        String local = text.substring(colon + 1);
        String uri = in.reader().getNamespaceContext().getNamespaceURI(prefix);
        if (uri == null || uri.isEmpty()) {
            diagnostics.error(at, "the prefix '" + prefix + "' in '" + text + "' is not declared; add xmlns:" + prefix
                    + "=\"<about URI of the model that defines " + local + ">\" to <taskModel>");
            return null;
        }
        return new TaskRef(uri, local);
    }

    private static String orEmpty(String s) {
        return s == null ? "" : s;
    }
}
