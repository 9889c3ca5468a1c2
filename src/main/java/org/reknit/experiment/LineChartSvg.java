package org.reknit.experiment;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;

import org.reknit.experiment.ChartCanvas.Anchor;

/**
 * A small line chart in the manner of the paper's Figure 7, as SVG or PNG from one layout: x the symbolic level
 * (0 to 1), y a share (0 to 100 %), one polyline with point markers per series, an interval bar at each point
 * that has one, ticks, axis labels, a note under the title and a legend. Points whose value is NaN (nothing to
 * measure) are left out of their line.
 */
public final class LineChartSvg {
    private static final int WIDTH = 640;
    private static final int HEIGHT = 420;
    private static final int LEFT = 70;
    private static final int RIGHT = 180;
    private static final int TOP = 45;
    private static final int BOTTOM = 60;
    private static final String[] COLOURS = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b",
            "#e377c2", "#17becf"};
    private static final String[] DASHES = {"", "6,3", "2,3", "8,3,2,3"};

    /** A value, and the interval around it ({@code lo}, {@code hi}; NaN when there is none). */
    public record Point(double x, double y, double lo, double hi) {
        public Point(double x, double y) {
            this(x, y, Double.NaN, Double.NaN);
        }

        boolean hasInterval() {
            return !Double.isNaN(lo) && !Double.isNaN(hi);
        }
    }

    public record Series(String name, List<Point> points) {
        public Series {
            points = List.copyOf(points);
        }
    }

    private LineChartSvg() { }

    public static String render(String title, String xLabel, String yLabel, List<Series> series) {
        return render(title, null, xLabel, yLabel, series);
    }

    /** {@code note}, if not null, is a line under the title (what the bars are, how many trials). */
    public static String render(String title, String note, String xLabel, String yLabel, List<Series> series) {
        SvgCanvas svg = new SvgCanvas(WIDTH, HEIGHT);
        draw(svg, title, note, xLabel, yLabel, series);
        return svg.finish();
    }

    /** The same chart as a PNG image, at twice the SVG's size. */
    public static byte[] renderPng(String title, String note, String xLabel, String yLabel, List<Series> series) {
        PngCanvas png = new PngCanvas(WIDTH, HEIGHT, 2);
        draw(png, title, note, xLabel, yLabel, series);
        return png.finish();
    }

    private static void draw(ChartCanvas c, String title, String note, String xLabel, String yLabel, List<Series> series) {
        double centre = WIDTH / 2.0 - RIGHT / 2.0 + LEFT / 2.0;
        c.text(centre, 24, Anchor.MIDDLE, 15, true, false, title);
        if (note != null) c.text(centre, 39, Anchor.MIDDLE, 10, false, false, note);
        axes(c, xLabel, yLabel);
        for (int i = 0; i < series.size(); i++) line(c, series.get(i), i);
        legend(c, series);
    }

    private static void axes(ChartCanvas c, String xLabel, String yLabel) {
        double x0 = px(0);
        double x1 = px(1);
        double y0 = py(0);
        double y1 = py(1);
        for (int i = 0; i <= 4; i++) {
            double v = i / 4.0;
            double x = px(v);
            c.line(x, y0, x, y1, "#e5e5e5", 1, "");
            c.line(x, y0, x, y0 + 5, "black", 1, "");
            c.text(x, y0 + 19, Anchor.MIDDLE, 12, false, false, String.format(Locale.ROOT, "%.2f", v));
        }
        for (int i = 0; i <= 5; i++) {
            double v = i / 5.0;
            double y = py(v);
            c.line(x0, y, x1, y, "#e5e5e5", 1, "");
            c.line(x0 - 5, y, x0, y, "black", 1, "");
            c.text(x0 - 8, y + 4, Anchor.END, 12, false, false, Math.round(v * 100) + "%");
        }
        c.line(x0, y0, x1, y0, "black", 1, "");
        c.line(x0, y0, x0, y1, "black", 1, "");
        c.text((x0 + x1) / 2, HEIGHT - 18, Anchor.MIDDLE, 12, false, false, xLabel);
        c.text(18, (y0 + y1) / 2, Anchor.MIDDLE, 12, false, true, yLabel);
    }

    private static void line(ChartCanvas c, Series series, int index) {
        String colour = COLOURS[index % COLOURS.length];
        String dash = DASHES[(index / COLOURS.length + index) % DASHES.length];
        // Series side by side get their bars shifted a little, so that overlapping intervals stay readable.
        double shift = (index % 4 - 1.5) * 3;
        List<double[]> points = new ArrayList<>();
        for (Point p : series.points()) {
            if (Double.isNaN(p.y()) || Double.isNaN(p.x())) continue;
            points.add(new double[] {px(p.x()), py(p.y())});
            if (p.hasInterval()) {
                double x = px(p.x()) + shift;
                c.line(x, py(p.lo()), x, py(p.hi()), colour, 1.2, "");
                c.line(x - 3, py(p.lo()), x + 3, py(p.lo()), colour, 1.2, "");
                c.line(x - 3, py(p.hi()), x + 3, py(p.hi()), colour, 1.2, "");
            }
        }
        c.polyline(points, colour, 2, dash, series.name());
        for (double[] xy : points) c.circle(xy[0], xy[1], 3.5, colour);
    }

    private static void legend(ChartCanvas c, List<Series> series) {
        double x = WIDTH - RIGHT + 20;
        double y = TOP + 10;
        c.rect(x - 10, y - 12, RIGHT - 25, 22 * series.size() + 30, "white", "#999");
        c.text(x, y + 4, Anchor.START, 12, true, false, "shape R x S x D");
        for (int i = 0; i < series.size(); i++) {
            double ly = y + 24 + 22 * i;
            String colour = COLOURS[i % COLOURS.length];
            String dash = DASHES[(i / COLOURS.length + i) % DASHES.length];
            c.line(x, ly - 4, x + 24, ly - 4, colour, 2, dash);
            c.circle(x + 12, ly - 4, 3.5, colour);
            c.text(x + 32, ly, Anchor.START, 12, false, false, series.get(i).name());
        }
    }

    private static double px(double x) {
        return LEFT + x * (WIDTH - LEFT - RIGHT);
    }

    private static double py(double y) {
        return HEIGHT - BOTTOM - y * (HEIGHT - TOP - BOTTOM);
    }
}
