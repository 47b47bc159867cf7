package raytracer.ui;

import java.util.List;
import java.util.Locale;
import raytracer.math.Rgb;
import raytracer.math.Vec3;
import raytracer.render.Framebuffer;
import raytracer.render.ShadingTrace;
import raytracer.render.ShadingTrace.Bounce;
import raytracer.render.ShadingTrace.Branch;
import raytracer.render.ShadingTrace.LightTerm;
import raytracer.scene.RenderSettings;
import raytracer.shading.Fresnel;
import raytracer.shading.Material;
import raytracer.shading.WhittedMaterial;

/**
 * Writes the pixel inspector's page: how the colour of one pixel was made, term by term, from
 * the {@link ShadingTrace} of the ray through its centre: first the tree of rays (each ray with
 * its weight and what it adds), then each ray in the tracer's order with its hit, normal, material,
 * light terms and what follows it. Pure formatting (HTML for a {@code JEditorPane}); stateless.
 */
final class InspectorReport {

    /**
     * What the inspector shows.
     *
     * @param x       column
     * @param y       row
     * @param pixel   the pixel's value in the framebuffer, or null when not rendered yet
     * @param sampling how the render sampled pixels
     * @param trace   the ray through the pixel's centre
     */
    record Pixel(int x, int y, Rgb pixel, RenderSettings sampling, ShadingTrace trace) {
    }

    private InspectorReport() {
    }

    static String html(Pixel p) {
        StringBuilder h = new StringBuilder(4096);
        h.append("<html><body>");
        h.append("<h2>Pixel (").append(p.x).append(", ").append(p.y).append(")</h2>");
        Rgb shown = p.pixel != null ? p.pixel : p.trace.color();
        h.append("<table cellspacing='0' cellpadding='2'>");
        row(h, "value", swatch(shown) + " " + rgb(shown));
        row(h, "8-bit", byte8(shown));
        RenderSettings rs = p.sampling;
        if (rs.samples() > 1 || rs.adaptive()) {
            String n = rs.samples() + " &times; " + rs.samples();
            if (rs.adaptive()) {
                n += " to " + rs.maxSamples() + " &times; " + rs.maxSamples() + " (adaptive)";
            }
            row(h, "samples", n + " rays averaged; below, the ray through the pixel's centre, which gives "
                    + rgb(p.trace.color()));
        } else if (p.pixel == null) {
            row(h, "", "<i>not rendered yet: the terms below are computed now</i>");
        }
        List<Bounce> nodes = p.trace.bounces();
        row(h, "rays", nodes.size() + (nodes.size() == 1 ? " ray" : " rays in the tree") + settling(p.trace));
        h.append("</table>");
        boolean transparent = nodes.stream().anyMatch(b -> b.refractionFactor() != null);
        h.append("<p class='formula'>C = kd Ia C + kd &Sigma; (N&middot;L) I C + ks &Sigma; (N&middot;H)<sup>n</sup> I C"
                + " + ks C C<sub>refl</sub>" + (transparent ? " + kt C C<sub>refr</sub>" : "") + "</p>");

        if (nodes.size() > 1) {
            tree(h, p.trace);
        }
        for (int i = 0; i < nodes.size(); i++) {
            bounce(h, nodes, i);
        }

        h.append("<h3>Sum</h3><table cellspacing='0' cellpadding='2'>");
        for (int i = 0; i < nodes.size(); i++) {
            Bounce b = nodes.get(i);
            row(h, label(nodes, i), swatch(b.contribution()) + " " + rgb(b.contribution()));
        }
        Rgb sum = p.trace.sum();
        row(h, "<b>colour</b>", swatch(sum) + " <b>" + rgb(sum) + "</b>"
                + (sum.max() > 1 ? " &nbsp;(clamped to 1 in the image)" : ""));
        h.append("</table></body></html>");
        return h.toString();
    }

    private static String settling(ShadingTrace t) {
        return switch (t.settling()) {
            case NONE -> "";
            case RESUMED -> "; the cutoff skipped rays that could have moved the 8-bit value, and these were then"
                    + " traced (marked <i>resumed</i>)";
            case STRICT -> "; the value lay too near an 8-bit rounding boundary for the cutoff: traced without it";
            case UNSETTLED -> "; <b>not settled</b>: the rays the cutoff skipped carry too much light to trace them"
                    + " all cheaply (deep glass), and the 8-bit value may differ from the model's";
        };
    }

    /** The tree at a glance: one line per ray, indented by its level, in the order of the tree. */
    private static void tree(StringBuilder h, ShadingTrace t) {
        h.append("<h3>Tree of rays</h3><table cellspacing='0' cellpadding='1'>");
        treeRows(h, t, 0);
        h.append("</table>");
    }

    private static void treeRows(StringBuilder h, ShadingTrace t, int i) {
        List<Bounce> nodes = t.bounces();
        Bounce b = nodes.get(i);
        String indent = "&nbsp;&nbsp;&nbsp;".repeat(b.level());
        String what = b.missed() ? "no hit" : b.kind() + " <span class='dim'>(object " + (b.object() + 1) + ")</span>";
        h.append("<tr><td>").append(indent).append(b.level() > 0 ? "&#8627; " : "").append(label(nodes, i))
                .append(": ").append(what).append(" &nbsp;<span class='dim'>weight</span> ").append(rgb(b.weight()))
                .append(" &nbsp;<span class='dim'>adds</span> ").append(swatch(b.contribution())).append(' ')
                .append(rgb(b.contribution())).append(b.resumed() ? " <i>resumed</i>" : "").append("</td></tr>");
        for (int c : t.children(i)) {
            treeRows(h, t, c);
        }
    }

    private static void bounce(StringBuilder h, List<Bounce> nodes, int i) {
        Bounce b = nodes.get(i);
        h.append("<h3>").append(label(nodes, i)).append(": ");
        if (b.missed()) {
            h.append("no hit").append(from(b)).append("</h3>");
            h.append("<table cellspacing='0' cellpadding='2'>");
            row(h, "ray", "from " + vec(b.origin()) + " along " + vec(b.direction()));
            row(h, "background", swatch(b.ambient()) + " " + rgb(b.ambient()));
            weight(h, b);
            h.append("</table>");
            return;
        }
        h.append(b.kind()).append(" <span class='dim'>(object ").append(b.object() + 1).append(")</span>")
                .append(from(b)).append("</h3>");
        h.append("<table cellspacing='0' cellpadding='2'>");
        row(h, "ray", "from " + vec(b.origin()) + " along " + vec(b.direction()));
        row(h, "hit", "t = " + num(b.t()) + " at " + vec(b.point()) + (b.refractionFactor() != null
                ? (b.entering() ? ", entering the object" : ", leaving the object") : ""));
        row(h, "normal N", vec(b.normal()));
        row(h, "material", material(b.material()));
        row(h, "ambient", swatch(b.ambient()) + " " + rgb(b.ambient()) + " &nbsp;<span class='dim'>kd Ia C</span>");
        for (LightTerm l : b.lights()) {
            light(h, l, b.lights().stream().anyMatch(o -> o.light() == l.light() && o.sample() > 0),
                    b.material().hasSpecular());
        }
        if (b.lights().isEmpty()) {
            row(h, "lights", "none");
        }
        row(h, "local", swatch(b.local()) + " " + rgb(b.local()) + " &nbsp;<span class='dim'>ambient + lights</span>");
        weight(h, b);
        switch (b.end()) {
            case REFLECTED -> {
                if (b.refractionFactor() != null) {
                    row(h, "reflection", "traced, weight factor " + rgb(b.reflection()));
                }
            }
            case DEPTH_BOUND -> row(h, "reflection", "none: the path has spawned all the rays the depth allows");
            case NOT_REFLECTIVE -> row(h, "reflection", "none: ks C is black");
            case CUTOFF -> row(h, "reflection", "none: its weight is below the contribution cutoff"
                    + (resumedChild(nodes, i, Branch.REFLECTION) ? "; traced afterwards (resumed)" : ""));
            default -> {
            }
        }
        if (b.refractionFactor() != null || b.refraction() == ShadingTrace.End.DEPTH_BOUND) {
            String eta = b.eta() > 0 ? ", &eta; " + num(b.eta()) : "";
            switch (b.refraction()) {
                case REFRACTED -> row(h, "refraction", "traced, weight factor " + rgb(b.refractionFactor()) + eta
                        + " &nbsp;<span class='dim'>kt C</span>");
                case TOTAL_INTERNAL_REFLECTION -> row(h, "refraction", "none: total internal reflection" + eta
                        + "; its weight kt C joins the reflected ray's");
                case DEPTH_BOUND -> row(h, "refraction", "none: the path has spawned all the rays the depth allows");
                case CUTOFF -> row(h, "refraction", "none: its weight is below the contribution cutoff"
                        + (resumedChild(nodes, i, Branch.REFRACTION) ? "; traced afterwards (resumed)" : ""));
                case NOT_TRANSPARENT -> row(h, "refraction", "none: kt C is black");
                default -> {
                }
            }
        }
        h.append("</table>");
    }

    private static boolean resumedChild(List<Bounce> nodes, int i, Branch branch) {
        for (int k = i + 1; k < nodes.size(); k++) {
            Bounce n = nodes.get(k);
            if (n.parent() == i && n.branch() == branch && n.resumed()) {
                return true;
            }
        }
        return false;
    }

    /** One light sample's row; {@code sampled}: the light has several samples, numbered from 1. */
    private static void light(StringBuilder h, LightTerm l, boolean sampled, boolean specular) {
        String name = "light " + (l.light() + 1) + (sampled ? " sample " + (l.sample() + 1) : "");
        String far = Double.isFinite(l.distance()) ? ", r " + num(l.distance()) : "";
        switch (l.visibility()) {
            case VISIBLE -> {
                boolean through = !l.transmittance().equals(Rgb.WHITE);
                row(h, name, "<b>visible</b>, N&middot;L " + num(l.nDotL()) + ", N&middot;H "
                        + (specular ? num(Math.max(0, l.nDotH())) : "not needed: ks = 0")
                        + ", I " + rgb(l.intensity()) + far
                        + (through ? ", through glass T " + rgb(l.transmittance())
                        + " &nbsp;<span class='dim'>product of kt C</span>" : ""));
                String t = through ? " T" : "";
                row(h, "&nbsp;&nbsp;diffuse", swatch(l.diffuse()) + " " + rgb(l.diffuse())
                        + " &nbsp;<span class='dim'>kd (N&middot;L) I" + t + " C</span>");
                row(h, "&nbsp;&nbsp;specular", swatch(l.specular()) + " " + rgb(l.specular())
                        + " &nbsp;<span class='dim'>ks (N&middot;H)<sup>n</sup> I" + t + " C</span>");
            }
            case SHADOWED -> row(h, name, "<b>shadowed</b>: something opaque lies between the point and the light"
                    + " (N&middot;L " + num(l.nDotL()) + far + ")");
            case BEHIND -> row(h, name, "<b>behind</b> the surface: N&middot;L " + num(l.nDotL()) + " &le; 0");
            case BEHIND_FACE -> row(h, name, "<b>hidden</b>: behind the triangle's own face, although the"
                    + " smooth normal faces it (N&middot;L " + num(l.nDotL()) + ")");
            case NO_RESPONSE -> row(h, name, "no effect: the material is black or has kd = ks = 0");
            case NOT_REACHED -> row(h, name, "<b>not reached</b>: the point lies outside the light's cone");
        }
    }

    /** "Primary ray", "Reflection 2", "Refraction 1" (the level), numbered in the tree when it has several rays. */
    private static String label(List<Bounce> nodes, int i) {
        Bounce b = nodes.get(i);
        String name = switch (b.branch()) {
            case PRIMARY -> "Primary ray";
            case REFLECTION -> "Reflection " + b.level();
            case REFRACTION -> "Refraction " + b.level();
        };
        return nodes.size() > 1 ? "#" + (i + 1) + " " + name : name;
    }

    private static String from(Bounce b) {
        return b.parent() >= 0 ? " <span class='dim'>&nbsp;(from #" + (b.parent() + 1) + ")</span>" : "";
    }

    /** The material's colour and coefficients. */
    static String material(Material m) {
        String text = swatch(m.color()) + " C " + rgb(m.color());
        if (m instanceof WhittedMaterial w) {
            text += ", kd " + num(w.kd()) + ", ks " + num(w.ks()) + ", n " + num(w.n());
            if (w.kt() > 0) {
                text += ", kt " + num(w.kt()) + ", ior " + num(w.ior());
                if (w.fresnel() != Fresnel.OFF) {
                    text += ", fresnel " + w.fresnel().name().toLowerCase(Locale.ROOT);
                }
            }
        }
        return text;
    }

    private static void weight(StringBuilder h, Bounce b) {
        if (b.level() > 0) {
            row(h, "weight", rgb(b.weight()) + " &nbsp;<span class='dim'>product of ks C (reflection) and kt C"
                    + " (refraction) along the path</span>");
            row(h, "adds", swatch(b.contribution()) + " " + rgb(b.contribution())
                    + " &nbsp;<span class='dim'>weight &times; local</span>");
        }
    }

    private static void row(StringBuilder h, String label, String value) {
        h.append("<tr><td class='k' valign='top' nowrap>").append(label).append("</td><td>").append(value).append("</td></tr>");
    }

    static String num(double v) {
        if (Double.isInfinite(v)) {
            return v > 0 ? "&infin;" : "-&infin;";
        }
        String s = String.format(Locale.ROOT, "%.4f", v);
        return s.equals("-0.0000") ? "0.0000" : s;
    }

    static String rgb(Rgb c) {
        return num(c.r()) + " " + num(c.g()) + " " + num(c.b());
    }

    private static String vec(Vec3 v) {
        return "&lt;" + num(v.x()) + ", " + num(v.y()) + ", " + num(v.z()) + "&gt;";
    }

    private static String byte8(Rgb c) {
        int r = Framebuffer.toByte(c.r()), g = Framebuffer.toByte(c.g()), b = Framebuffer.toByte(c.b());
        return String.format(Locale.ROOT, "%d %d %d &nbsp;<span class='dim'>#%02X%02X%02X</span>", r, g, b, r, g, b);
    }

    private static String swatch(Rgb c) {
        int r = Framebuffer.toByte(c.r()), g = Framebuffer.toByte(c.g()), b = Framebuffer.toByte(c.b());
        return String.format(Locale.ROOT, "<font color='#%02X%02X%02X'>&#9632;</font>", r, g, b);
    }
}
