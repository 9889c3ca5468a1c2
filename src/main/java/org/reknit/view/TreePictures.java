package org.reknit.view;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Locale;

import org.reknit.api.RunReport;
import org.reknit.engine.Node;
import org.reknit.interaction.Interaction;

/**
 * Writes the picture a file name asks for: {@code .svg} or {@code .dot} of the tree, {@code .html} of the whole
 * run (of a dialogue: a page of its tree). For a {@link org.reknit.api.Session}, {@link SessionPictures} keeps what
 * the whole-run page needs; for an {@link Interaction}, {@link #status} draws its tree now.
 */
public final class TreePictures {
    /** A picture's kind, from its file name's extension ({@link #formatOf}). */
    public enum Format { SVG, DOT, HTML }

    /** What a command says when a file name asks for no picture it can draw. */
    public static final String NAMES = "name a file ending in .svg, .dot or .html";

    private TreePictures() { }

    /** The format of a file name, or null when its extension is none of {@code .svg}, {@code .dot}, {@code .html}. */
    public static Format formatOf(Path file) {
        String name = file.getFileName() == null ? "" : file.getFileName().toString().toLowerCase(Locale.ROOT);
        if (name.endsWith(".svg")) return Format.SVG;
        if (name.endsWith(".dot") || name.endsWith(".gv")) return Format.DOT;
        if (name.endsWith(".html") || name.endsWith(".htm")) return Format.HTML;
        return null;
    }

    /** The tree of {@code goal} now (SVG or DOT), or the recorded run with its final tree (HTML). */
    public static String render(Format format, Node goal, RunRecorder run, RunReport report) {
        TreeShot tree = TreeShot.of(goal);
        String title = report.goal() + ": " + report.outcome();
        return switch (format) {
            case SVG -> SvgTree.render(tree, title);
            case DOT -> DotTree.render(tree, title);
            case HTML -> HtmlRunPage.render(run, report, tree);
        };
    }

    /**
     * The tree of a dialogue now, as its {@code status} prints it: every top-level plan, side by side, the title
     * naming the focus. HTML is a page of that picture.
     */
    public static String status(Interaction interaction, Format format) {
        TreeShot tree = TreeShot.of(interaction.tops());
        Node focus = interaction.focus();
        String title = "status" + (focus == null ? "" : ": focus " + focus.path());
        return switch (format) {
            case SVG -> SvgTree.render(tree, title);
            case DOT -> DotTree.render(tree, title);
            case HTML -> HtmlRunPage.renderTree(title, tree);
        };
    }

    /** Writes a picture, making the file's folder if it is missing. */
    public static void write(Path file, String picture) throws IOException {
        Path dir = file.toAbsolutePath().getParent();
        if (dir != null) Files.createDirectories(dir);
        Files.writeString(file, picture, StandardCharsets.UTF_8);
    }
}
