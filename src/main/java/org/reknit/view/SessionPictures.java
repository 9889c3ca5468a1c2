package org.reknit.view;

import java.io.IOException;
import java.nio.file.Path;
import java.util.Objects;

import org.reknit.api.RunReport;
import org.reknit.api.Session;

/**
 * The pictures of a session's run, for embedders (what {@code reknit run --tree FILE} writes): watch the session
 * before {@code run()}, then draw the final tree or the whole run. The tree can also be drawn while the run goes
 * on (from a listener, between steps). It lives here, above {@code org.reknit.api}, because the pictures read the
 * session and its report, and each layer depends only on those below it.
 *
 * <pre>{@code
 * SessionPictures pictures = SessionPictures.watch(session);
 * RunReport report = session.run();
 * pictures.write(Path.of("run.html"), report);   // or tree.svg, tree.dot
 * }</pre>
 */
public final class SessionPictures {
    private final Session session;
    private final RunRecorder recorder;

    private SessionPictures(Session session) {
        this.session = session;
        this.recorder = new RunRecorder(() -> session.engine().goal());
    }

    /** Starts recording what the whole-run page needs; call before {@code run()} to have all of it. */
    public static SessionPictures watch(Session session) {
        SessionPictures pictures = new SessionPictures(Objects.requireNonNull(session, "session"));
        session.subscribe(pictures.recorder);
        return pictures;
    }

    /** The goal's tree now, as SVG or DOT; the HTML page needs the report ({@link #render(TreePictures.Format, RunReport)}). */
    public String tree(TreePictures.Format format, String title) {
        if (format == TreePictures.Format.HTML) {
            throw new IllegalArgumentException("the page of a run needs its report: render(HTML, report)");
        }
        TreeShot tree = TreeShot.of(session.engine().goal());
        return format == TreePictures.Format.SVG ? SvgTree.render(tree, title) : DotTree.render(tree, title);
    }

    /** The final tree (SVG, DOT) or the whole run (HTML), titled with the goal and outcome. */
    public String render(TreePictures.Format format, RunReport report) {
        return TreePictures.render(format, session.engine().goal(), recorder, report);
    }

    /** Writes {@link #render} in the format the file's name asks for ({@code .svg}, {@code .dot}, {@code .html}). */
    public void write(Path file, RunReport report) throws IOException {
        TreePictures.Format format = TreePictures.formatOf(file);
        if (format == null) throw new IllegalArgumentException(file + ": " + TreePictures.NAMES);
        TreePictures.write(file, render(format, report));
    }

    /** What was recorded so far: the timeline and each breakdown. */
    public RunRecorder recorder() {
        return recorder;
    }
}
