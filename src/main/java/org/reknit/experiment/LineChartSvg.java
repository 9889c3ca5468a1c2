package org.reknit.experiment;

import java.util.List;
import java.util.Locale;

/**
 * A small SVG line chart in the manner of the paper's Figure 7: x the symbolic level (0 to 1), y a share
 * (0 to 100 %), one polyline with point markers per series, ticks, axis labels and a legend. Points
 * whose value is NaN (nothing to measure) are left out of their line.
 */
public final class LineChartSvg {
    private static final int WIDTH = 640;
    private static final int HEIGHT = 420;
    private static final int LEFT = 70;
    private static final int RIGHT = 150;
    private static final int TOP = 45;
    private static final int BOTTOM = 60;
    private static final String[] COLOURS = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b",
            "#e377c2", "#17becf"};
    private static final String[] DASHES = {"", "6,3", "2,3", "8,3,2,3"};

    public record Point(double x, double y) { }

    public record Series(String name, List<Point> points) {
        public Series {
            points = List.copyOf(points);
        }
    }

    private LineChartSvg() { }

    public static String render(String title, String xLabel, String yLabel, List<Series> series) {
        StringBuilder svg = new StringBuilder();
        svg.append("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
        svg.append(String.format(Locale.ROOT, "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%d\" height=\"%d\" "
                + "viewBox=\"0 0 %d %d\" font-family=\"Helvetica, Arial, sans-serif\" font-size=\"12\">\n",
                WIDTH, HEIGHT, WIDTH, HEIGHT));
        svg.append("<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n");
        text(svg, WIDTH / 2.0 - RIGHT / 2.0 + LEFT / 2.0, 24, "middle", "font-size=\"15\" font-weight=\"bold\"", title);
        axes(svg, xLabel, yLabel);
        for (int i = 0; i < series.size(); i++) line(svg, series.get(i), i);
        legend(svg, series);
        svg.append("</svg>\n");
        return svg.toString();
    }

    private static void axes(StringBuilder svg, String xLabel, String yLabel) {
        double x0 = px(0);
        double x1 = px(1);
        double y0 = py(0);
        double y1 = py(1);
        for (int i = 0; i <= 4; i++) {
            double v = i / 4.0;
            double x = px(v);
            svg.append(String.format(Locale.ROOT, "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" "
                    + "stroke=\"#e5e5e5\"/>\n", x, y0, x, y1));
            svg.append(String.format(Locale.ROOT, "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" "
                    + "stroke=\"black\"/>\n", x, y0, x, y0 + 5));
            text(svg, x, y0 + 19, "middle", "", String.format(Locale.ROOT, "%.2f", v));
        }
        for (int i = 0; i <= 5; i++) {
            double v = i / 5.0;
            double y = py(v);
            svg.append(String.format(Locale.ROOT, "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" "
                    + "stroke=\"#e5e5e5\"/>\n", x0, y, x1, y));
            svg.append(String.format(Locale.ROOT, "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" "
                    + "stroke=\"black\"/>\n", x0 - 5, y, x0, y));
            text(svg, x0 - 8, y + 4, "end", "", Math.round(v * 100) + "%");
        }
        svg.append(String.format(Locale.ROOT, "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" "
                + "stroke=\"black\"/>\n", x0, y0, x1, y0));
        svg.append(String.format(Locale.ROOT, "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" "
                + "stroke=\"black\"/>\n", x0, y0, x0, y1));
        text(svg, (x0 + x1) / 2, HEIGHT - 18, "middle", "", xLabel);
        double cy = (y0 + y1) / 2;
        svg.append(String.format(Locale.ROOT, "<text x=\"18\" y=\"%.1f\" text-anchor=\"middle\" "
                + "transform=\"rotate(-90 18 %.1f)\">%s</text>\n", cy, cy, escape(yLabel)));
    }

    private static void line(StringBuilder svg, Series series, int index) {
        String colour = COLOURS[index % COLOURS.length];
        String dash = DASHES[(index / COLOURS.length + index) % DASHES.length];
        StringBuilder points = new StringBuilder();
        StringBuilder markers = new StringBuilder();
        for (Point p : series.points()) {
            if (Double.isNaN(p.y()) || Double.isNaN(p.x())) continue;
            if (points.length() > 0) points.append(' ');
            points.append(String.format(Locale.ROOT, "%.1f,%.1f", px(p.x()), py(p.y())));
            markers.append(String.format(Locale.ROOT, "<circle cx=\"%.1f\" cy=\"%.1f\" r=\"3.5\" fill=\"%s\"/>\n",
                    px(p.x()), py(p.y()), colour));
        }
        svg.append("<polyline fill=\"none\" stroke=\"").append(colour).append("\" stroke-width=\"2\"");
        if (!dash.isEmpty()) svg.append(" stroke-dasharray=\"").append(dash).append('"');
        svg.append(" points=\"").append(points).append("\"><title>").append(escape(series.name()))
                .append("</title></polyline>\n");
        svg.append(markers);
    }

    private static void legend(StringBuilder svg, List<Series> series) {
        double x = WIDTH - RIGHT + 20;
        double y = TOP + 10;
        svg.append(String.format(Locale.ROOT, "<rect x=\"%.1f\" y=\"%.1f\" width=\"%d\" height=\"%d\" fill=\"white\" "
                + "stroke=\"#999\"/>\n", x - 10, y - 12, RIGHT - 25, 22 * series.size() + 30));
        text(svg, x, y + 4, "start", "font-weight=\"bold\"", "shape R x S x D");
        for (int i = 0; i < series.size(); i++) {
            double ly = y + 24 + 22 * i;
            String colour = COLOURS[i % COLOURS.length];
            String dash = DASHES[(i / COLOURS.length + i) % DASHES.length];
            svg.append(String.format(Locale.ROOT, "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"%s\" "
                    + "stroke-width=\"2\"%s/>\n", x, ly - 4, x + 24, ly - 4, colour,
                    dash.isEmpty() ? "" : " stroke-dasharray=\"" + dash + "\""));
            svg.append(String.format(Locale.ROOT, "<circle cx=\"%.1f\" cy=\"%.1f\" r=\"3.5\" fill=\"%s\"/>\n",
                    x + 12, ly - 4, colour));
            text(svg, x + 32, ly, "start", "", series.get(i).name());
        }
    }

    private static double px(double x) {
        return LEFT + x * (WIDTH - LEFT - RIGHT);
    }

    private static double py(double y) {
        return HEIGHT - BOTTOM - y * (HEIGHT - TOP - BOTTOM);
    }

    private static void text(StringBuilder svg, double x, double y, String anchor, String extra, String content) {
        svg.append(String.format(Locale.ROOT, "<text x=\"%.1f\" y=\"%.1f\" text-anchor=\"%s\"%s>%s</text>\n",
                x, y, anchor, extra.isEmpty() ? "" : " " + extra, escape(content)));
    }

    static String escape(String s) {
        return s.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;").replace("\"", "&quot;");
    }
}
