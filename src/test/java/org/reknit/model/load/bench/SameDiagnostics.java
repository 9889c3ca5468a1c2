package org.reknit.model.load.bench;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.AbstractMap;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.Random;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import java.util.stream.Stream;
import org.reknit.experiment.Shape;
import org.reknit.experiment.SyntheticModelGenerator;
import org.reknit.model.load.LoadResult;
import org.reknit.model.load.ModelLoader;

/**
 * Checks that this build's loader gives exactly what a baseline build's gives (models, diagnostics with their
 * messages and positions) on every model file it finds, on synthetic models, and on damaged copies of them:
 * a speed-up of the loader must not change what it says.
 * Usage: SameDiagnostics BASELINE_CLASSES [MUTANTS_PER_FILE] [DIRS...]
 *        (defaults 40 mutants; dirs models, src/test/resources, ../shared/corpus)
 */
public final class SameDiagnostics {
    private static final Pattern ATTRIBUTE = Pattern.compile("\\s([\\w:]+)=\"([^\"]*)\"");
    private static final Pattern START_TAG = Pattern.compile("<([\\w:]+)[^>]*>");
    private static final String[] ODD_VALUES = {"maybe", "-1", "a b", "1:2:3", "", " x\t", "unbounded", "0", "&amp;x", "\n y"};
    private static final String[] INSERTS = {"<bogus/>", "junk", "<!-- c -->", "<?pi x?>", "<![CDATA[ x ]]>", "<s:bogus/>",
        "<dc:title xmlns:dc=\"http://purl.org/dc/elements/1.1/\">t</dc:title>", "<step name=\"z\" task=\"Q\"/>",
        "<input name=\"w\" type=\"string\"/>", "<precondition>true</precondition>", "</task>", "&lt;", "\r\n\t",
        "<x:y xmlns:x=\"urn:other\"/>", "<binding slot=\"$this.q\" value=\"1\"/>", "<applicable>1</applicable>"};

    private SameDiagnostics() { }

    public static void main(String[] args) throws Exception {
        BaselineLoader baseline = new BaselineLoader(Path.of(args[0]));
        int mutants = args.length > 1 ? Integer.parseInt(args[1]) : 40;
        List<String> dirs = args.length > 2 ? List.of(args).subList(2, args.length) : List.of("models", "src/test/resources", "../shared/corpus");
        List<Map.Entry<String, String>> files = new ArrayList<>();
        for (String dir : dirs) files.addAll(xmlFiles(Path.of(dir)));
        for (String shape : List.of("3x3x3", "1x5x4")) {
            files.add(entry(shape + ".xml", new SyntheticModelGenerator().generate(Shape.parse(shape), 0.5, 0, 1L).modelXml()));
        }
        Map.Entry<String, String> disco = files.stream().filter(f -> f.getKey().endsWith("disco/Disco.xml")).findFirst().orElse(null);
        Random random = new Random(42);
        int compared = 0;
        int differing = 0;
        for (Map.Entry<String, String> file : files) {
            List<String> versions = new ArrayList<>(List.of(file.getValue()));
            int n = file.getValue().length() > 100_000 ? mutants / 8 : mutants;
            for (int i = 0; i < n; i++) versions.add(mutate(file.getValue(), random));
            for (int i = 0; i < versions.size(); i++) {
                List<Map.Entry<String, String>> docs = new ArrayList<>();
                if (disco != null && file != disco) docs.add(disco);
                docs.add(entry(file.getKey(), versions.get(i)));
                for (List<Map.Entry<String, String>> load : List.of(docs.subList(docs.size() - 1, docs.size()), docs)) {
                    String expected = baseline.describe(load);
                    String actual = describe(load);
                    compared++;
                    if (!expected.equals(actual)) {
                        differing++;
                        if (differing <= 5) {
                            System.out.printf("DIFFERENT: %s version %d%n--- baseline%n%s%n--- this%n%s%n", file.getKey(), i,
                                    tail(expected), tail(actual));
                            Path dump = Path.of("target", "same-diagnostics-" + differing + ".xml");
                            Files.writeString(dump, versions.get(i));
                            System.out.println("(document written to " + dump + ")");
                        }
                    }
                    if (docs.size() == 1) break;
                }
            }
        }
        System.out.printf("%d loads compared over %d files, %d differ%n", compared, files.size(), differing);
        if (differing > 0) System.exit(1);
    }

    private static String describe(List<Map.Entry<String, String>> documents) {
        LoadResult r = new ModelLoader().loadStrings(documents);
        return r.models() + "\n" + r.diagnostics();
    }

    private static String tail(String description) {
        int nl = description.lastIndexOf('\n');
        return description.substring(nl + 1);
    }

    /** One random damage: a cut, a changed or dropped attribute, an insertion, an edited tag or line ends. */
    static String mutate(String xml, Random random) {
        if (xml.isEmpty()) return "<";
        switch (random.nextInt(8)) {
            case 0:
                return xml.substring(0, random.nextInt(xml.length()));
            case 1: {
                Matcher m = nth(ATTRIBUTE, xml, random);
                if (m == null) return xml;
                return xml.substring(0, m.start(2)) + ODD_VALUES[random.nextInt(ODD_VALUES.length)] + xml.substring(m.end(2));
            }
            case 2: {
                Matcher m = nth(ATTRIBUTE, xml, random);
                return m == null ? xml : xml.substring(0, m.start()) + xml.substring(m.end());
            }
            case 3: {
                int at = xml.indexOf('>', random.nextInt(xml.length()));
                if (at < 0) return xml;
                return xml.substring(0, at + 1) + INSERTS[random.nextInt(INSERTS.length)] + xml.substring(at + 1);
            }
            case 4: {
                Matcher m = nth(START_TAG, xml, random);
                if (m == null) return xml;
                String tag = m.group();
                String edited = random.nextBoolean() ? tag.replace(m.group(1), m.group(1) + "x")
                        : tag.endsWith("/>") ? tag : tag.substring(0, tag.length() - 1) + " s:strips=\"open(?d)\" s:foo=\"1\">";
                return xml.substring(0, m.start()) + edited + xml.substring(m.end());
            }
            case 5:
                return xml.replace("\n", "\r\n");
            case 6: {
                Matcher m = nth(START_TAG, xml, random);
                return m == null ? xml : xml.substring(0, m.start()) + xml.substring(m.end());
            }
            default: {
                String[] lines = xml.split("\n", -1);
                int i = random.nextInt(lines.length);
                StringBuilder sb = new StringBuilder();
                for (int k = 0; k < lines.length; k++) {
                    sb.append(lines[k]).append(k < lines.length - 1 ? "\n" : "");
                    if (k == i) sb.append("\n").append(lines[k]);
                }
                return sb.toString();
            }
        }
    }

    private static Matcher nth(Pattern p, String xml, Random random) {
        Matcher m = p.matcher(xml);
        List<int[]> found = new ArrayList<>();
        while (m.find()) found.add(new int[]{m.start()});
        if (found.isEmpty()) return null;
        m.find(found.get(random.nextInt(found.size()))[0]);
        return m;
    }

    private static List<Map.Entry<String, String>> xmlFiles(Path dir) throws IOException {
        if (!Files.isDirectory(dir)) return List.of();
        try (Stream<Path> s = Files.walk(dir)) {
            List<Map.Entry<String, String>> out = new ArrayList<>();
            for (Path p : s.filter(p -> p.toString().endsWith(".xml")).sorted().toList()) {
                out.add(entry(p.toString(), new String(Files.readAllBytes(p), StandardCharsets.UTF_8)));
            }
            return out;
        }
    }

    private static Map.Entry<String, String> entry(String name, String xml) {
        return new AbstractMap.SimpleEntry<>(name, xml);
    }
}
