package raytracer.accuracy;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.image.BufferedImage;
import java.util.List;
import org.knowm.xchart.BitmapEncoder;
import org.knowm.xchart.XYChart;
import org.knowm.xchart.XYChartBuilder;
import org.knowm.xchart.XYSeries;
import org.knowm.xchart.style.Styler;
import org.knowm.xchart.style.XYStyler;
import org.knowm.xchart.style.markers.SeriesMarkers;

/**
 * The plot of error against render time for one scene: one series per family of settings and the
 * Pareto front, on logarithmic axes. Stateless.
 */
public final class ErrorTimePlot {

    private static final Color[] COLOURS = {
        new Color(0x1f77b4), new Color(0xd62728), new Color(0x2ca02c), new Color(0xff7f0e), new Color(0x9467bd)};

    private ErrorTimePlot() {
    }

    /** The plot of {@code result} as an image of {@code width x height}. */
    public static BufferedImage draw(AccuracyStudy.SceneResult result, int width, int height) {
        XYChart chart = new XYChartBuilder().width(width).height(height)
                .title("Error against time: " + result.scene().name())
                .xAxisTitle("render time (ms, log scale)").yAxisTitle("RMSE against the reference (8-bit units, log)")
                .build();
        XYStyler style = chart.getStyler();
        style.setDefaultSeriesRenderStyle(XYSeries.XYSeriesRenderStyle.Scatter);
        style.setXAxisLogarithmic(true);
        style.setYAxisLogarithmic(true);
        style.setXAxisDecimalPattern("0.#");
        style.setYAxisDecimalPattern("0.##");
        style.setLegendPosition(Styler.LegendPosition.OutsideS);
        style.setLegendLayout(Styler.LegendLayout.Horizontal);
        style.setChartBackgroundColor(Color.WHITE);
        style.setMarkerSize(8);
        List<Measurement> all = result.measurements();
        int c = 0;
        for (Setting.Family family : Setting.Family.values()) {
            List<Measurement> rows = all.stream().filter(m -> m.setting().family() == family).toList();
            if (rows.isEmpty()) {
                continue;
            }
            XYSeries s = chart.addSeries(family.title(), millis(rows), rmse(rows));
            s.setMarkerColor(COLOURS[c % COLOURS.length]);
            s.setMarker(family == Setting.Family.UNIFORM ? SeriesMarkers.SQUARE
                    : family == Setting.Family.ADAPTIVE ? SeriesMarkers.DIAMOND : SeriesMarkers.CIRCLE);
            if (family == Setting.Family.UNIFORM) {
                s.setXYSeriesRenderStyle(XYSeries.XYSeriesRenderStyle.Line);
                s.setLineColor(COLOURS[c % COLOURS.length]);
            }
            c++;
        }
        List<Measurement> front = ParetoFront.of(all);
        XYSeries f = chart.addSeries("Pareto front", millis(front), rmse(front));
        f.setXYSeriesRenderStyle(XYSeries.XYSeriesRenderStyle.Line);
        f.setMarker(SeriesMarkers.NONE);
        f.setLineColor(Color.GRAY);
        f.setLineStyle(new BasicStroke(1.5f, BasicStroke.CAP_BUTT, BasicStroke.JOIN_MITER, 10, new float[] {6, 4}, 0));
        return BitmapEncoder.getBufferedImage(chart);
    }

    private static double[] millis(List<Measurement> rows) {
        return rows.stream().mapToDouble(m -> m.seconds() * 1e3).toArray();
    }

    private static double[] rmse(List<Measurement> rows) {
        // A log axis cannot show 0: an exact image is drawn at 0.01.
        return rows.stream().mapToDouble(m -> Math.max(m.error().rmse(), 0.01)).toArray();
    }
}
