package org.reknit.architecture;

import java.io.DataInputStream;
import java.io.IOException;
import java.io.InputStream;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Collection;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.TreeMap;
import java.util.TreeSet;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import java.util.stream.Stream;

/**
 * Which top-level classes of Reknit refer to which, read from the compiled classes' constant pools: the
 * classes a class names (CONSTANT_Class) and every type in its descriptors and signatures (fields, methods,
 * generics). A nested class counts as part of its top-level class, so {@code Engine$Frame} is {@code Engine}.
 * Types mentioned only in constants the compiler inlined leave no trace, as for {@code jdeps}.
 */
final class ClassGraph {
    private static final String PREFIX = "org/reknit/";
    private static final Pattern TYPE_IN_DESCRIPTOR = Pattern.compile("L(org/reknit/[\\w/$]+)[;<]");

    private final Map<String, Set<String>> edges;
    private final Set<String> classes;

    private ClassGraph(Map<String, Set<String>> edges, Set<String> classes) {
        this.edges = edges;
        this.classes = classes;
    }

    /** Reads every {@code .class} file under {@code root} (e.g. {@code target/classes}). */
    static ClassGraph of(Path root) {
        Map<String, Set<String>> edges = new TreeMap<>();
        Set<String> classes = new TreeSet<>();
        try (Stream<Path> files = Files.walk(root)) {
            for (Path p : (Iterable<Path>) files.filter(f -> f.toString().endsWith(".class"))::iterator) {
                String internal = root.relativize(p).toString().replace('\\', '/').replaceFirst("\\.class$", "");
                classes.add(internal);
                String name = topLevel(internal);
                Set<String> out = edges.computeIfAbsent(name, k -> new TreeSet<>());
                try (InputStream in = Files.newInputStream(p)) {
                    for (String ref : references(in)) {
                        String target = topLevel(ref);
                        if (!target.equals(name)) out.add(target);
                    }
                }
            }
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
        edges.values().forEach(out -> out.retainAll(edges.keySet()));
        return new ClassGraph(edges, classes);
    }

    /** Every class, nested ones included ({@code org/reknit/engine/Engine$Frame}, {@code ...$1} for anonymous ones). */
    Set<String> classes() {
        return classes;
    }

    /** Top-level class names, {@code org/reknit/engine/Engine}, each with the classes it refers to. */
    Map<String, Set<String>> edges() {
        return edges;
    }

    /** The same graph between packages ({@code org/reknit/model/load}). */
    Map<String, Set<String>> packageEdges() {
        Map<String, Set<String>> packages = new TreeMap<>();
        edges.forEach((from, tos) -> {
            Set<String> out = packages.computeIfAbsent(packageOf(from), k -> new TreeSet<>());
            for (String to : tos) if (!packageOf(to).equals(packageOf(from))) out.add(packageOf(to));
        });
        return packages;
    }

    static String packageOf(String className) {
        return className.substring(0, className.lastIndexOf('/'));
    }

    private static String topLevel(String internalName) {
        int dollar = internalName.indexOf('$', internalName.lastIndexOf('/') + 1);
        return dollar < 0 ? internalName : internalName.substring(0, dollar);
    }

    /** The Reknit classes a class file names, from its constant pool (JVMS 4.4). */
    private static Set<String> references(InputStream raw) throws IOException {
        DataInputStream in = new DataInputStream(raw);
        if (in.readInt() != 0xCAFEBABE) throw new IOException("not a class file");
        in.readUnsignedShort();
        in.readUnsignedShort();
        int count = in.readUnsignedShort();
        String[] utf8 = new String[count];
        List<Integer> classNames = new ArrayList<>();
        for (int i = 1; i < count; i++) {
            int tag = in.readUnsignedByte();
            switch (tag) {
                case 1 -> utf8[i] = in.readUTF();
                case 7 -> classNames.add(in.readUnsignedShort());
                case 8, 16, 19, 20 -> in.readUnsignedShort();
                case 15 -> in.skipBytes(3);
                case 3, 4, 9, 10, 11, 12, 17, 18 -> in.skipBytes(4);
                case 5, 6 -> {
                    in.skipBytes(8);
                    i++;
                }
                default -> throw new IOException("unknown constant pool tag " + tag);
            }
        }
        Set<String> refs = new TreeSet<>();
        for (int index : classNames) {
            String name = utf8[index];
            if (name.startsWith(PREFIX)) refs.add(name);
            else if (name.startsWith("[")) addDescriptorTypes(name, refs);
        }
        // Descriptors and signatures are plain UTF-8 entries: a type used only in a field or a parameter.
        for (String s : utf8) if (s != null && s.indexOf('L') >= 0) addDescriptorTypes(s, refs);
        return refs;
    }

    private static void addDescriptorTypes(String descriptor, Collection<String> refs) {
        Matcher m = TYPE_IN_DESCRIPTOR.matcher(descriptor);
        while (m.find()) refs.add(m.group(1));
    }
}
