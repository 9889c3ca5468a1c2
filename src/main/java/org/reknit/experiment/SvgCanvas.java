package org.reknit.experiment;

import java.util.List;
import java.util.Locale;

/** {@link ChartCanvas} writing SVG elements. */
final class SvgCanvas implements ChartCanvas {
    private final StringBuilder svg = new StringBuilder();

    SvgCanvas(int width, int height) {
        svg.append("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
        svg.append(String.format(Locale.ROOT, "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%d\" height=\"%d\" "
                + "viewBox=\"0 0 %d %d\" font-family=\"Helvetica, Arial, sans-serif\" font-size=\"12\">\n",
                width, height, width, height));
        svg.append("<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n");
    }

    String finish() {
        return svg.append("</svg>\n").toString();
    }

    @Override
    public void rect(double x, double y, double w, double h, String fill, String stroke) {
        svg.append(String.format(Locale.ROOT, "<rect x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" height=\"%.1f\" fill=\"%s\" stroke=\"%s\"/>\n",
                x, y, w, h, fill, stroke));
    }

    @Override
    public void line(double x1, double y1, double x2, double y2, String colour, double width, String dash) {
        svg.append(String.format(Locale.ROOT, "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"%s\"%s%s/>\n",
                x1, y1, x2, y2, colour, width == 1 ? "" : String.format(Locale.ROOT, " stroke-width=\"%s\"", trim(width)),
                dash.isEmpty() ? "" : " stroke-dasharray=\"" + dash + "\""));
    }

    @Override
    public void polyline(List<double[]> points, String colour, double width, String dash, String title) {
        StringBuilder p = new StringBuilder();
        for (double[] xy : points) {
            if (p.length() > 0) p.append(' ');
            p.append(String.format(Locale.ROOT, "%.1f,%.1f", xy[0], xy[1]));
        }
        svg.append("<polyline fill=\"none\" stroke=\"").append(colour).append("\" stroke-width=\"").append(trim(width)).append('"');
        if (!dash.isEmpty()) svg.append(" stroke-dasharray=\"").append(dash).append('"');
        svg.append(" points=\"").append(p).append("\"><title>").append(XmlText.escape(title)).append("</title></polyline>\n");
    }

    @Override
    public void circle(double cx, double cy, double r, String fill) {
        svg.append(String.format(Locale.ROOT, "<circle cx=\"%.1f\" cy=\"%.1f\" r=\"%s\" fill=\"%s\"/>\n", cx, cy, trim(r), fill));
    }

    @Override
    public void text(double x, double y, Anchor anchor, double size, boolean bold, boolean rotated, String content) {
        svg.append(String.format(Locale.ROOT, "<text x=\"%.1f\" y=\"%.1f\" text-anchor=\"%s\"", x, y, anchor.name().toLowerCase(Locale.ROOT)));
        if (size != 12) svg.append(" font-size=\"").append(trim(size)).append('"');
        if (bold) svg.append(" font-weight=\"bold\"");
        if (rotated) svg.append(String.format(Locale.ROOT, " transform=\"rotate(-90 %.1f %.1f)\"", x, y));
        svg.append('>').append(XmlText.escape(content)).append("</text>\n");
    }

    private static String trim(double v) {
        return v == Math.rint(v) ? String.valueOf((long) v) : String.valueOf(v);
    }
}
