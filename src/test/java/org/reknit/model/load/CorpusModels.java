package org.reknit.model.load;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import java.util.stream.Stream;

/**
 * The read-only Disco corpus beside the repository, and a load order for each of its files worked out
 * from the models' own {@code about} and {@code xmlns:prefix} declarations.
 */
final class CorpusModels {
    static final Path ROOT = Path.of("../shared/corpus/disco-models");
    private static final Pattern ABOUT = Pattern.compile("\\babout\\s*=\\s*\"([^\"]+)\"");
    private static final Pattern PREFIX = Pattern.compile("\\bxmlns:\\w+\\s*=\\s*\"([^\"]+)\"");

    private final Map<Path, String> aboutOf = new HashMap<>();
    private final Map<String, List<Path>> filesAbout = new HashMap<>();
    private final Map<Path, List<String>> usesOf = new HashMap<>();

    static boolean present() {
        return Files.isDirectory(ROOT);
    }

    static List<Path> modelFiles() {
        List<Path> out = new ArrayList<>();
        for (String folder : List.of("disco", "task")) {
            try (Stream<Path> s = Files.list(ROOT.resolve(folder))) {
                s.filter(p -> p.toString().endsWith(".xml") && !p.getFileName().toString().equals("schemas.xml"))
                        .sorted().forEach(out::add);
            } catch (IOException e) {
                throw new UncheckedIOException(e);
            }
        }
        return out;
    }

    CorpusModels(List<Path> files) {
        for (Path f : files) {
            String text = read(f);
            Matcher a = ABOUT.matcher(text);
            String about = a.find() ? a.group(1) : f.toString();
            aboutOf.put(f, about);
            filesAbout.computeIfAbsent(about, k -> new ArrayList<>()).add(f);
            List<String> uses = new ArrayList<>();
            Matcher m = PREFIX.matcher(text);
            while (m.find()) uses.add(m.group(1));
            usesOf.put(f, uses);
        }
    }

    /** The files to load for {@code file}: the models it refers to (from its own folder first), then itself. */
    List<Path> loadOrderFor(Path file) {
        Set<Path> order = new LinkedHashSet<>();
        visit(file, order, new LinkedHashSet<>());
        return new ArrayList<>(order);
    }

    private void visit(Path file, Set<Path> order, Set<Path> visiting) {
        if (order.contains(file) || !visiting.add(file)) return;
        for (String uri : usesOf.getOrDefault(file, List.of())) {
            Path dep = provider(uri, file.getParent());
            if (dep != null && !dep.equals(file)) visit(dep, order, visiting);
        }
        order.add(file);
    }

    private Path provider(String uri, Path preferredFolder) {
        List<Path> candidates = filesAbout.getOrDefault(uri, List.of());
        for (Path p : candidates) if (p.getParent().equals(preferredFolder)) return p;
        return candidates.isEmpty() ? null : candidates.get(0);
    }

    private static String read(Path f) {
        try {
            return Files.readString(f);
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }
}
