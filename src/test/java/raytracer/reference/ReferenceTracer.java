package raytracer.reference;

import java.util.ArrayList;
import java.util.List;
import raytracer.accel.Bvh;
import raytracer.geometry.Box;
import raytracer.geometry.Cone;
import raytracer.geometry.Csg;
import raytracer.geometry.Cylinder;
import raytracer.geometry.Disc;
import raytracer.geometry.Plane;
import raytracer.geometry.Shape;
import raytracer.geometry.Sphere;
import raytracer.geometry.Torus;
import raytracer.geometry.Transformed;
import raytracer.geometry.Triangle;
import raytracer.geometry.TriangleMesh;
import raytracer.math.Rgb;
import raytracer.math.Transform;
import raytracer.math.Vec3;
import raytracer.scene.Camera;
import raytracer.scene.Scene;
import raytracer.scene.SceneObject;
import raytracer.shading.AreaLight;
import raytracer.shading.Attenuation;
import raytracer.shading.DirectionalLight;
import raytracer.shading.Fresnel;
import raytracer.shading.Light;
import raytracer.shading.PointLight;
import raytracer.shading.SpotLight;
import raytracer.shading.WhittedMaterial;

/**
 * The image a scene should give, by a small raytracer written from docs/model.md and the
 * definitions of the shapes (docs/scene-language.md) alone. It reads the scene's description (the
 * camera's vectors; each shape's numbers through its accessors: centres, radii, corners, axes, a
 * transform's matrix, a CSG node's operation and children, a group's shapes; each light's and
 * material's parameters) and shares no code with the renderer: its own camera rays, its own
 * intersections, its own recursive Whitted shading with the lights' formulas, shadows through
 * glass, refraction and Fresnel, no cutoff, no acceleration structure but a box around each mesh,
 * group, transformed shape and CSG node.
 *
 * <h2>Intersections</h2>
 * <ul>
 * <li>Sphere: the geometric quadratic, its discriminant from the foot of the perpendicular.
 * Plane: divided through. Triangle: Möller and Trumbore. Disc: its plane, then the distance from
 * the centre, within {@code [hole, radius]}.</li>
 * <li>Box: the slab test (Kay and Kajiya) over the whole line.</li>
 * <li>Cylinder and cone, one code (a cylinder is a cone of equal radii): in an orthonormal frame
 * of the axis, the quadric {@code x^2 + y^2 = (r0 + k z)^2} as a quadratic in {@code t} from the
 * point of the line nearest the middle of the axis; a closed one is the convex set of the points
 * with {@code Q <= 0} (an interval, or two half-lines when the line crosses both nappes) between
 * the end planes; an open one, the roots with {@code 0 <= z <= h}.</li>
 * <li>Torus: in its frame, in units of its major radius, from the point of the line nearest its
 * centre, the quartic {@code (|p|^2 + R^2 - r^2)^2 - 4 R^2 (x^2 + z^2)} is bracketed on the line's
 * span in the bounding sphere and the slab {@code |y| <= r}: the roots of its second derivative (a
 * quadratic) split the span where its derivative is monotonic, bisection finds the derivative's
 * roots (the quartic's critical points), and between two critical points the quartic is monotonic,
 * so it has a root exactly where it changes sign, found by bisection to the last bit.</li>
 * <li>Transformed shape: the ray mapped by the inverse affine map (inverted here from the matrix),
 * its direction normalised; the hit point mapped back, the normal by the inverse transpose.</li>
 * <li>CSG: each child's intervals inside it along the whole line (a plane is the half-space
 * opposite its normal), merged in order of {@code t} with the inside state of each child; where
 * the combined state (any, all, or the first and none of the others) changes is a surface of the
 * result, of the first child (in order) whose own crossing goes that way. Crossings at the same
 * {@code t} are applied together, so a face shared by two children in the same numbers is no
 * surface. A subtracted child's surface has its normal reversed (into the hole); its leaf's material.</li>
 * <li>Group (an instance's definition): the nearest of its shapes.</li>
 * </ul>
 * Each leaf of a composite is numbered depth first, children in order (the numbering of
 * {@link SceneObject#material(int)}).
 *
 * <p>Secondary rays start 1e-9 of the point's magnitude off the surface (an epsilon, not the
 * renderer's error bound). The one thing it takes from the renderer is the interpolated normal of a
 * smooth mesh ({@code surfaceAt(...).shadingNormal()}), which the scene's description does not
 * hold; a jittered area light is taken at its cells' centres. Test code; not thread-safe.
 */
public final class ReferenceTracer {

    /** A ray or a line: origin and unit direction. */
    private record Line(Vec3 o, Vec3 d) {
        Vec3 at(double t) {
            return o.plus(d.times(t));
        }
    }

    /**
     * A point of a surface met along a line: its parameter, its leaf, the point (put back on the
     * surface), the outward geometric normal (unit) and, for a smooth mesh, the shading normal (else null).
     */
    private record Surf(double t, int leaf, Vec3 p, Vec3 n, Vec3 shading) {
        Surf flipped() {
            return new Surf(t, leaf, p, n.negate(), shading == null ? null : shading.negate());
        }
    }

    /** A stretch {@code t0 < t1} of a line inside a solid, with its entry and exit surfaces (null at infinity). */
    private record Span(double t0, Surf in, double t1, Surf out) {
    }

    private static final List<Span> NONE = List.of();

    // ------------------------------------------------------------------------------ the nodes

    /** A shape: its nearest hit, and for a solid the spans of a line inside it. */
    private abstract static class Node {
        /** Bounds in the frame of the node's parent, min x, y, z then max x, y, z, padded; null when unbounded. */
        double[] box;

        /** The nearest surface with {@code 0 < t < tMax}, or null. */
        abstract Surf hit(Line l, double tMax);

        boolean solid() {
            return false;
        }

        /** For a solid: the spans of the whole line inside it, in order, disjoint, none empty. */
        List<Span> spans(Line l) {
            throw new UnsupportedOperationException();
        }
    }

    /** A solid whose nearest hit is the first end of its spans ahead. */
    private abstract static class Solid extends Node {
        @Override
        boolean solid() {
            return true;
        }

        @Override
        Surf hit(Line l, double tMax) {
            for (Span s : spans(l)) {
                if (s.t0 > 0) {
                    return s.t0 < tMax ? s.in : null;
                }
                if (s.t1 > 0) {
                    return s.t1 < tMax ? s.out : null;
                }
            }
            return null;
        }
    }

    private static final class SphereNode extends Solid {
        final Vec3 c;
        final double r;
        final int leaf;

        SphereNode(Vec3 c, double r, int leaf) {
            this.c = c;
            this.r = r;
            this.leaf = leaf;
            box = padded(c.x() - r, c.y() - r, c.z() - r, c.x() + r, c.y() + r, c.z() + r);
        }

        /** Both roots, in order, or null. */
        double[] roots(Line l) {
            Vec3 o = l.o, d = l.d;
            double fx = o.x() - c.x(), fy = o.y() - c.y(), fz = o.z() - c.z();
            double b = fx * d.x() + fy * d.y() + fz * d.z();
            // the squared distance from the centre to the line, computed from the foot of the perpendicular
            double hx = fx - b * d.x(), hy = fy - b * d.y(), hz = fz - b * d.z();
            double disc = r * r - (hx * hx + hy * hy + hz * hz);
            if (disc < 0) {
                return null;
            }
            double q = -b - Math.copySign(Math.sqrt(disc), b);
            if (q == 0) {
                return new double[] {0, 0};
            }
            double f = Math.sqrt(fx * fx + fy * fy + fz * fz);
            double t1 = q, t2 = (f - r) * (f + r) / q;
            return new double[] {Math.min(t1, t2), Math.max(t1, t2)};
        }

        @Override
        Surf hit(Line l, double tMax) {
            double[] q = roots(l);
            if (q == null) {
                return null;
            }
            double t = q[0] > 0 ? q[0] : q[1];
            return t > 0 && t < tMax ? at(l, t) : null;
        }

        @Override
        List<Span> spans(Line l) {
            double[] q = roots(l);
            return q == null || !(q[0] < q[1]) ? NONE : List.of(new Span(q[0], at(l, q[0]), q[1], at(l, q[1])));
        }

        Surf at(Line l, double t) {
            Vec3 n = unit(l.at(t).minus(c));
            return new Surf(t, leaf, c.plus(n.times(r)), n, null);
        }
    }

    private static final class PlaneNode extends Solid {
        final Vec3 p, n;
        final int leaf;

        PlaneNode(Vec3 p, Vec3 n, int leaf) {
            this.p = p;
            this.n = n;
            this.leaf = leaf;
        }

        @Override
        Surf hit(Line l, double tMax) {
            double den = n.dot(l.d);
            if (den == 0) {
                return null;
            }
            double t = p.minus(l.o).dot(n) / den;
            return t > 0 && t < tMax ? at(l, t) : null;
        }

        /** The half-space opposite the normal: {@code (x - p).n < 0}. */
        @Override
        List<Span> spans(Line l) {
            double den = n.dot(l.d), num = p.minus(l.o).dot(n);
            if (den == 0) {
                return num > 0 ? List.of(new Span(Double.NEGATIVE_INFINITY, null, Double.POSITIVE_INFINITY, null)) : NONE;
            }
            double t = num / den;
            return den > 0 ? List.of(new Span(Double.NEGATIVE_INFINITY, null, t, at(l, t)))
                    : List.of(new Span(t, at(l, t), Double.POSITIVE_INFINITY, null));
        }

        Surf at(Line l, double t) {
            Vec3 x = l.at(t);
            return new Surf(t, leaf, x.minus(n.times(x.minus(p).dot(n))), n, null);
        }
    }

    /** Möller and Trumbore: {@code v} holds the vertex a, the edges b - a and c - a, and the unit normal. */
    private static double triangle(double[] v, Line l) {
        Vec3 o = l.o, d = l.d;
        double e1x = v[3], e1y = v[4], e1z = v[5], e2x = v[6], e2y = v[7], e2z = v[8];
        double px = d.y() * e2z - d.z() * e2y, py = d.z() * e2x - d.x() * e2z, pz = d.x() * e2y - d.y() * e2x;
        double det = e1x * px + e1y * py + e1z * pz;
        if (det == 0) {
            return -1;
        }
        double inv = 1 / det;
        double tx = o.x() - v[0], ty = o.y() - v[1], tz = o.z() - v[2];
        double u = (tx * px + ty * py + tz * pz) * inv;
        if (u < 0 || u > 1) {
            return -1;
        }
        double qx = ty * e1z - tz * e1y, qy = tz * e1x - tx * e1z, qz = tx * e1y - ty * e1x;
        double w = (d.x() * qx + d.y() * qy + d.z() * qz) * inv;
        if (w < 0 || u + w > 1) {
            return -1;
        }
        return (e2x * qx + e2y * qy + e2z * qz) * inv;
    }

    /** Vertices, then the edges e1 = b - a, e2 = c - a, then the unit normal e1 x e2. */
    private static double[] triangle(Vec3 a, Vec3 b, Vec3 c) {
        Vec3 e1 = b.minus(a), e2 = c.minus(a), n = unit(e1.cross(e2));
        return new double[] {a.x(), a.y(), a.z(), e1.x(), e1.y(), e1.z(), e2.x(), e2.y(), e2.z(), n.x(), n.y(), n.z()};
    }

    private static final class TriangleNode extends Node {
        final double[] v;
        final int leaf;

        TriangleNode(Vec3 a, Vec3 b, Vec3 c, int leaf) {
            v = triangle(a, b, c);
            this.leaf = leaf;
            box = padded(Math.min(a.x(), Math.min(b.x(), c.x())), Math.min(a.y(), Math.min(b.y(), c.y())),
                    Math.min(a.z(), Math.min(b.z(), c.z())), Math.max(a.x(), Math.max(b.x(), c.x())),
                    Math.max(a.y(), Math.max(b.y(), c.y())), Math.max(a.z(), Math.max(b.z(), c.z())));
        }

        @Override
        Surf hit(Line l, double tMax) {
            double t = triangle(v, l);
            return t > 0 && t < tMax ? new Surf(t, leaf, l.at(t), new Vec3(v[9], v[10], v[11]), null) : null;
        }
    }

    private static final class MeshNode extends Node {
        final List<double[]> triangles = new ArrayList<>();
        final TriangleMesh mesh;
        final int leaf;

        MeshNode(TriangleMesh mesh, int leaf) {
            this.mesh = mesh.hasNormals() ? mesh : null;
            this.leaf = leaf;
            double[] q = new double[9];
            double[] b = {Double.MAX_VALUE, Double.MAX_VALUE, Double.MAX_VALUE, -Double.MAX_VALUE, -Double.MAX_VALUE,
                -Double.MAX_VALUE};
            for (int i = 0; i < mesh.triangleCount(); i++) {
                mesh.vertices(i, q, 0);
                for (int k = 0; k < 9; k++) {
                    b[k % 3] = Math.min(b[k % 3], q[k]);
                    b[3 + k % 3] = Math.max(b[3 + k % 3], q[k]);
                }
                triangles.add(triangle(new Vec3(q[0], q[1], q[2]), new Vec3(q[3], q[4], q[5]), new Vec3(q[6], q[7], q[8])));
            }
            box = padded(b[0], b[1], b[2], b[3], b[4], b[5]);
        }

        @Override
        Surf hit(Line l, double tMax) {
            double best = tMax;
            int which = -1;
            for (int i = 0; i < triangles.size(); i++) {
                double t = triangle(triangles.get(i), l);
                if (t > 0 && t < best) {
                    best = t;
                    which = i;
                }
            }
            if (which < 0) {
                return null;
            }
            double[] v = triangles.get(which);
            Vec3 shading = null;
            if (mesh != null) {
                var sp = mesh.surfaceAt(new raytracer.geometry.Ray(l.o, l.d), best, which);
                shading = sp.isSmooth() ? sp.shadingNormal() : null;
            }
            return new Surf(best, leaf, l.at(best), new Vec3(v[9], v[10], v[11]), shading);
        }
    }

    private static final class BoxNode extends Solid {
        final double[] lo, hi;
        final int leaf;

        BoxNode(Vec3 min, Vec3 max, int leaf) {
            lo = new double[] {min.x(), min.y(), min.z()};
            hi = new double[] {max.x(), max.y(), max.z()};
            this.leaf = leaf;
            box = padded(lo[0], lo[1], lo[2], hi[0], hi[1], hi[2]);
        }

        @Override
        List<Span> spans(Line l) {
            double[] o = {l.o.x(), l.o.y(), l.o.z()}, d = {l.d.x(), l.d.y(), l.d.z()};
            double tn = Double.NEGATIVE_INFINITY, tf = Double.POSITIVE_INFINITY;
            int an = -1, af = -1;
            for (int k = 0; k < 3; k++) {
                if (d[k] == 0) {
                    if (o[k] < lo[k] || o[k] > hi[k]) {
                        return NONE;
                    }
                    continue;
                }
                double a = (lo[k] - o[k]) / d[k], b = (hi[k] - o[k]) / d[k];
                double near = Math.min(a, b), far = Math.max(a, b);
                if (near > tn) {
                    tn = near;
                    an = k;
                }
                if (far < tf) {
                    tf = far;
                    af = k;
                }
            }
            if (!(tn < tf) || an < 0) {
                return NONE;
            }
            // entering through the low face when moving toward +axis, leaving through the high one
            return List.of(new Span(tn, face(l, tn, an, d[an] < 0), tf, face(l, tf, af, d[af] > 0)));
        }

        Surf face(Line l, double t, int axis, boolean high) {
            Vec3 x = l.at(t);
            double[] p = {x.x(), x.y(), x.z()};
            for (int k = 0; k < 3; k++) {
                p[k] = Math.max(lo[k], Math.min(hi[k], p[k]));
            }
            p[axis] = high ? hi[axis] : lo[axis];
            double[] n = new double[3];
            n[axis] = high ? 1 : -1;
            return new Surf(t, leaf, new Vec3(p[0], p[1], p[2]), new Vec3(n[0], n[1], n[2]), null);
        }
    }

    /**
     * A cylinder ({@code r0 = r1}) or a cone between {@code base} and {@code cap}, with radius
     * {@code r0 + k z} at height {@code z} along the axis; closed (a solid) or open (the side alone).
     */
    private static final class TubeNode extends Solid {
        final Vec3 b, a, u, v;
        final double h, r0, r1, k;
        final boolean open;
        final int leaf;

        TubeNode(Vec3 base, double r0, Vec3 cap, double r1, boolean open, int leaf) {
            this.b = base;
            Vec3 axis = cap.minus(base);
            this.h = axis.length();
            this.a = axis.times(1 / h);
            // u: across the axis, from the coordinate axis least aligned with it; v completes the frame
            Vec3 e = Math.abs(a.x()) <= Math.abs(a.y()) && Math.abs(a.x()) <= Math.abs(a.z()) ? Vec3.X
                    : Math.abs(a.y()) <= Math.abs(a.z()) ? Vec3.Y : Vec3.Z;
            this.u = unit(e.cross(a));
            this.v = a.cross(u);
            this.r0 = r0;
            this.r1 = r1;
            this.k = (r1 - r0) / h;
            this.open = open;
            this.leaf = leaf;
            double r = Math.max(r0, r1);
            box = padded(Math.min(base.x(), cap.x()) - r, Math.min(base.y(), cap.y()) - r,
                    Math.min(base.z(), cap.z()) - r, Math.max(base.x(), cap.x()) + r,
                    Math.max(base.y(), cap.y()) + r, Math.max(base.z(), cap.z()) + r);
        }

        @Override
        boolean solid() {
            return !open;
        }

        /**
         * The line in the frame from its point nearest the middle of the axis: {@code w[0..2]}
         * origin, {@code w[3..5]} direction, {@code w[6]} the parameter of that point on the line.
         */
        double[] frame(Line l) {
            Vec3 f = l.o.minus(b);
            double ox = f.dot(u), oy = f.dot(v), oz = f.dot(a);
            double dx = l.d.dot(u), dy = l.d.dot(v), dz = l.d.dot(a);
            double s = -(ox * dx + oy * dy + (oz - h / 2) * dz);
            return new double[] {ox + s * dx, oy + s * dy, oz + s * dz, dx, dy, dz, s};
        }

        /** The quadratic {@code Q(t) = A t^2 + 2 B t + C} of the side, {@code Q < 0} inside: {A, B, C}. */
        double[] quadric(double[] w) {
            double wz = r0 + k * w[2];
            double qa = w[3] * w[3] + w[4] * w[4] - k * k * w[5] * w[5];
            double qb = w[0] * w[3] + w[1] * w[4] - k * w[5] * wz;
            double qc = w[0] * w[0] + w[1] * w[1] - wz * wz;
            return new double[] {qa, qb, qc};
        }

        /** The real roots of {@code Q}, in order (none, one or two). */
        static double[] roots(double[] q) {
            double qa = q[0], qb = q[1], qc = q[2];
            if (qa == 0) {
                return qb == 0 ? new double[0] : new double[] {-qc / (2 * qb)};
            }
            double disc = qb * qb - qa * qc;
            if (disc < 0) {
                return new double[0];
            }
            double s = -(qb + Math.copySign(Math.sqrt(disc), qb));
            if (s == 0) {
                return new double[] {0, 0};
            }
            double t0 = s / qa, t1 = qc / s;
            return new double[] {Math.min(t0, t1), Math.max(t0, t1)};
        }

        @Override
        Surf hit(Line l, double tMax) {
            if (!open) {
                return super.hit(l, tMax);
            }
            double[] w = frame(l);
            for (double t : roots(quadric(w))) {
                double z = w[2] + t * w[5], tw = t + w[6];
                if (tw > 0 && tw < tMax && z >= 0 && z <= h) {
                    return side(w, t);
                }
            }
            return null;
        }

        @Override
        List<Span> spans(Line l) {
            double[] w = frame(l);
            double[] q = quadric(w);
            // Where Q <= 0: an interval, two half-lines, everything or nothing ({t0, t1} pairs).
            double inf = Double.POSITIVE_INFINITY;
            List<double[]> parts = new ArrayList<>();
            double[] r = roots(q);
            if (q[0] > 0) {
                if (r.length == 2 && r[0] < r[1]) {
                    parts.add(new double[] {r[0], r[1]});
                }
            } else if (q[0] < 0) {
                if (r.length == 2) {
                    parts.add(new double[] {-inf, r[0]});
                    parts.add(new double[] {r[1], inf});
                } else {
                    parts.add(new double[] {-inf, inf});
                }
            } else if (r.length == 1) {
                parts.add(q[1] > 0 ? new double[] {-inf, r[0]} : new double[] {r[0], inf});
            } else if (q[2] <= 0) {
                parts.add(new double[] {-inf, inf});
            }
            // The slab between the end planes: 0 <= z <= h.
            double s0, s1;
            int f0 = 1, f1 = 2;
            if (w[5] == 0) {
                if (w[2] < 0 || w[2] > h) {
                    return NONE;
                }
                s0 = -inf;
                s1 = inf;
            } else {
                double ta = -w[2] / w[5], tb = (h - w[2]) / w[5];
                s0 = Math.min(ta, tb);
                s1 = Math.max(ta, tb);
                if (w[5] < 0) {
                    f0 = 2;
                    f1 = 1;
                }
            }
            List<Span> out = new ArrayList<>();
            for (double[] p : parts) {
                double t0 = p[0], t1 = p[1];
                int e0 = 0, e1 = 0;
                if (s0 > t0) {
                    t0 = s0;
                    e0 = f0;
                }
                if (s1 < t1) {
                    t1 = s1;
                    e1 = f1;
                }
                if (t0 < t1 && t0 > -inf && t1 < inf) {
                    out.add(new Span(t0 + w[6], surface(w, t0, e0), t1 + w[6], surface(w, t1, e1)));
                }
            }
            return out;
        }

        Surf surface(double[] w, double t, int face) {
            if (face == 0) {
                return side(w, t);
            }
            double x = w[0] + t * w[3], y = w[1] + t * w[4];
            double r = face == 1 ? r0 : r1, rho = Math.sqrt(x * x + y * y);
            if (rho > r) {
                x = rho > 0 ? x * r / rho : 0;
                y = rho > 0 ? y * r / rho : 0;
            }
            return out(t + w[6], x, y, face == 1 ? 0 : h, new Vec3(0, 0, face == 1 ? -1 : 1));
        }

        /** A point of the side: moved radially onto it; the normal, the gradient of {@code rho - (r0 + k z)}. */
        Surf side(double[] w, double t) {
            double x = w[0] + t * w[3], y = w[1] + t * w[4], z = w[2] + t * w[5];
            z = Math.max(0, Math.min(h, z));
            double rho = Math.sqrt(x * x + y * y), wz = r0 + k * z;
            if (!(rho > 0) || !(wz > 0)) { // the apex (or the axis)
                return out(t + w[6], 0, 0, z, new Vec3(0, 0, r1 == 0 && z > h / 2 ? 1 : -1));
            }
            double cx = x / rho, cy = y / rho;
            return out(t + w[6], cx * wz, cy * wz, z, unit(new Vec3(cx, cy, -k)));
        }

        Surf out(double t, double x, double y, double z, Vec3 n) {
            Vec3 p = b.plus(u.times(x)).plus(v.times(y)).plus(a.times(z));
            return new Surf(t, leaf, p, unit(u.times(n.x()).plus(v.times(n.y())).plus(a.times(n.z()))), null);
        }
    }

    private static final class DiscNode extends Node {
        final Vec3 c, n;
        final double radius, hole;
        final int leaf;

        DiscNode(Disc disc, int leaf) {
            c = disc.center();
            n = unit(disc.normal());
            radius = disc.radius();
            hole = disc.hole();
            this.leaf = leaf;
            box = padded(c.x() - radius, c.y() - radius, c.z() - radius, c.x() + radius, c.y() + radius,
                    c.z() + radius);
        }

        @Override
        Surf hit(Line l, double tMax) {
            double den = n.dot(l.d);
            if (den == 0) {
                return null;
            }
            Vec3 f = l.o.minus(c);
            double t = -f.dot(n) / den;
            if (!(t > 0 && t < tMax)) {
                return null;
            }
            Vec3 q = f.plus(l.d.times(t));
            double d2 = q.dot(q);
            if (d2 > radius * radius || d2 < hole * hole) {
                return null;
            }
            return new Surf(t, leaf, c.plus(q.minus(n.times(q.dot(n)))), n, null);
        }
    }

    /** A ring torus about the y axis, centred on the origin. */
    private static final class TorusNode extends Solid {
        final double major, minor;
        final int leaf;

        TorusNode(double major, double minor, int leaf) {
            this.major = major;
            this.minor = minor;
            this.leaf = leaf;
            double e = major + minor;
            box = padded(-e, -minor, -e, e, minor, e);
        }

        @Override
        List<Span> spans(Line l) {
            double s = 1 / major, rr = minor / major;
            Vec3 d = l.d;
            double dx = d.x(), dy = d.y(), dz = d.z();
            // In units of R, from the point of the line nearest the centre (parameter sh).
            double ox = l.o.x() * s, oy = l.o.y() * s, oz = l.o.z() * s;
            double sh = -(ox * dx + oy * dy + oz * dz);
            ox += sh * dx;
            oy += sh * dy;
            oz += sh * dz;
            double m = ox * ox + oy * oy + oz * oz, big = (1 + rr) * (1 + rr);
            if (!(m < big)) {
                return NONE;
            }
            double half = Math.sqrt(big - m);
            double lo = -half, hi = half;
            if (dy != 0) {
                double a = (-rr - oy) / dy, b = (rr - oy) / dy;
                lo = Math.max(lo, Math.min(a, b));
                hi = Math.min(hi, Math.max(a, b));
            } else if (!(Math.abs(oy) < rr)) {
                return NONE;
            }
            if (!(lo < hi)) {
                return NONE;
            }
            lo -= 1e-9;
            hi += 1e-9;
            double f = ox * dx + oy * dy + oz * dz, e = m + 1 - rr * rr;
            // (t^2 + 2 f t + e)^2 - 4 ((dx^2 + dz^2) t^2 + 2 (ox dx + oz dz) t + ox^2 + oz^2)
            double[] c = {e * e - 4 * (ox * ox + oz * oz), 4 * e * f - 8 * (ox * dx + oz * dz),
                4 * f * f + 2 * e - 4 * (dx * dx + dz * dz), 4 * f, 1};
            double[] c1 = {c[1], 2 * c[2], 3 * c[3], 4 * c[4]};
            double[] c2 = {c1[1], 2 * c1[2], 3 * c1[3]};
            // The critical points of the derivative (roots of the quadratic), then its roots: the quartic's.
            List<Double> cuts = new ArrayList<>();
            cuts.add(lo);
            for (double t : TubeNode.roots(new double[] {c2[2], c2[1] / 2, c2[0]})) {
                if (t > lo && t < hi) {
                    cuts.add(t);
                }
            }
            cuts.add(hi);
            List<Double> critical = new ArrayList<>();
            critical.add(lo);
            critical.addAll(signChanges(c1, cuts));
            critical.add(hi);
            List<Double> roots = signChanges(c, critical);
            List<Span> out = new ArrayList<>();
            boolean inside = eval(c, lo) < 0;
            double start = lo;
            for (double t : roots) {
                if (inside) {
                    out.add(new Span(major * (start + sh), at(ox, oy, oz, d, start, sh), major * (t + sh),
                            at(ox, oy, oz, d, t, sh)));
                } else {
                    start = t;
                }
                inside = !inside;
            }
            return out;
        }

        /** The surface at parameter {@code t} (units of R) from the moved origin: onto the tube about the nearest core point. */
        Surf at(double ox, double oy, double oz, Vec3 d, double t, double sh) {
            double x = (ox + t * d.x()) * major, y = (oy + t * d.y()) * major, z = (oz + t * d.z()) * major;
            double rho = Math.sqrt(x * x + z * z);
            double cx = rho > 0 ? major * x / rho : major, cz = rho > 0 ? major * z / rho : 0;
            Vec3 n = unit(new Vec3(x - cx, y, z - cz));
            return new Surf(major * (t + sh), leaf, new Vec3(cx, 0, cz).plus(n.times(minor)), n, null);
        }

        static double eval(double[] c, double t) {
            double v = 0;
            for (int i = c.length - 1; i >= 0; i--) {
                v = v * t + c[i];
            }
            return v;
        }

        /**
         * The roots of the polynomial {@code c} between consecutive {@code cuts}, on each of which
         * it is monotonic: one wherever its sign (0 counted positive) differs at the two ends, by
         * bisection until the bracket cannot shrink (or is
         * 2^-56 of its ends' size, at most 1: units of R).
         */
        static List<Double> signChanges(double[] c, List<Double> cuts) {
            List<Double> out = new ArrayList<>();
            for (int i = 0; i + 1 < cuts.size(); i++) {
                double a = cuts.get(i), b = cuts.get(i + 1);
                boolean na = eval(c, a) < 0;
                if (na == (eval(c, b) < 0) || !(a < b)) {
                    continue;
                }
                for (int it = 0; it < 200; it++) {
                    double mid = 0.5 * (a + b);
                    if (!(mid > a && mid < b) || b - a <= 0x1p-56 * Math.max(1, Math.max(-a, b))) {
                        break;
                    }
                    if ((eval(c, mid) < 0) == na) {
                        a = mid;
                    } else {
                        b = mid;
                    }
                }
                out.add(0.5 * (a + b));
            }
            return out;
        }
    }

    /** A shape seen through {@code x -> M x + T}. */
    private static final class TransformNode extends Node {
        final Node child;
        /** Row-major: the matrix, its inverse, the translation. */
        final double[] m, inv;
        final Vec3 tr;

        TransformNode(Node child, Transform t) {
            this.child = child;
            Vec3 cx = t.direction(Vec3.X), cy = t.direction(Vec3.Y), cz = t.direction(Vec3.Z);
            m = new double[] {cx.x(), cy.x(), cz.x(), cx.y(), cy.y(), cz.y(), cx.z(), cy.z(), cz.z()};
            tr = t.translation();
            inv = inverse(m);
            if (child.box != null) {
                double[] b = child.box;
                double[] w = {Double.MAX_VALUE, Double.MAX_VALUE, Double.MAX_VALUE, -Double.MAX_VALUE,
                    -Double.MAX_VALUE, -Double.MAX_VALUE};
                for (int i = 0; i < 8; i++) {
                    Vec3 p = pointOut(new Vec3(b[(i & 1) == 0 ? 0 : 3], b[(i & 2) == 0 ? 1 : 4], b[(i & 4) == 0 ? 2 : 5]));
                    for (int k = 0; k < 3; k++) {
                        w[k] = Math.min(w[k], p.get(k));
                        w[3 + k] = Math.max(w[3 + k], p.get(k));
                    }
                }
                box = padded(w[0], w[1], w[2], w[3], w[4], w[5]);
            }
        }

        /** The inverse of a 3 x 3 matrix: its adjugate over its determinant. */
        static double[] inverse(double[] a) {
            double c00 = a[4] * a[8] - a[5] * a[7], c01 = a[5] * a[6] - a[3] * a[8], c02 = a[3] * a[7] - a[4] * a[6];
            double det = a[0] * c00 + a[1] * c01 + a[2] * c02;
            return new double[] {c00 / det, (a[2] * a[7] - a[1] * a[8]) / det, (a[1] * a[5] - a[2] * a[4]) / det,
                c01 / det, (a[0] * a[8] - a[2] * a[6]) / det, (a[2] * a[3] - a[0] * a[5]) / det,
                c02 / det, (a[1] * a[6] - a[0] * a[7]) / det, (a[0] * a[4] - a[1] * a[3]) / det};
        }

        static Vec3 times(double[] a, Vec3 x) {
            return new Vec3(a[0] * x.x() + a[1] * x.y() + a[2] * x.z(), a[3] * x.x() + a[4] * x.y() + a[5] * x.z(),
                    a[6] * x.x() + a[7] * x.y() + a[8] * x.z());
        }

        Vec3 pointOut(Vec3 p) {
            return times(m, p).plus(tr);
        }

        @Override
        boolean solid() {
            return child.solid();
        }

        /** The line in the child's frame, with a unit direction; {@code len[0]} the factor from its t to the world's. */
        Line local(Line l, double[] len) {
            Vec3 d = times(inv, l.d);
            len[0] = d.length();
            return new Line(times(inv, l.o.minus(tr)), d.times(1 / len[0]));
        }

        Surf out(Surf s, double len) {
            Vec3 n = s.n;
            // the inverse transpose
            Vec3 nw = unit(new Vec3(inv[0] * n.x() + inv[3] * n.y() + inv[6] * n.z(),
                    inv[1] * n.x() + inv[4] * n.y() + inv[7] * n.z(), inv[2] * n.x() + inv[5] * n.y() + inv[8] * n.z()));
            Vec3 sw = null;
            if (s.shading != null) {
                Vec3 q = s.shading;
                sw = unit(new Vec3(inv[0] * q.x() + inv[3] * q.y() + inv[6] * q.z(),
                        inv[1] * q.x() + inv[4] * q.y() + inv[7] * q.z(), inv[2] * q.x() + inv[5] * q.y() + inv[8] * q.z()));
            }
            return new Surf(s.t / len, s.leaf, pointOut(s.p), nw, sw);
        }

        @Override
        Surf hit(Line l, double tMax) {
            double[] len = new double[1];
            Line in = local(l, len);
            Surf s = child.hit(in, tMax * len[0]);
            if (s == null) {
                return null;
            }
            Surf w = out(s, len[0]);
            return w.t > 0 && w.t < tMax ? w : null;
        }

        @Override
        List<Span> spans(Line l) {
            double[] len = new double[1];
            List<Span> out = new ArrayList<>();
            for (Span s : child.spans(local(l, len))) {
                out.add(new Span(s.t0 / len[0], s.in == null ? null : out(s.in, len[0]), s.t1 / len[0],
                        s.out == null ? null : out(s.out, len[0])));
            }
            return out;
        }
    }

    private static final class CsgNode extends Solid {
        final Csg.Operation op;
        final List<Node> children;

        CsgNode(Csg.Operation op, List<Node> children) {
            this.op = op;
            this.children = children;
            double[] b = children.get(0).box;
            for (int i = 1; i < children.size() && op != Csg.Operation.DIFFERENCE; i++) {
                double[] c = children.get(i).box;
                if (op == Csg.Operation.UNION) {
                    b = b == null || c == null ? null : new double[] {Math.min(b[0], c[0]), Math.min(b[1], c[1]),
                        Math.min(b[2], c[2]), Math.max(b[3], c[3]), Math.max(b[4], c[4]), Math.max(b[5], c[5])};
                } else if (c != null) {
                    b = b == null ? c : new double[] {Math.max(b[0], c[0]), Math.max(b[1], c[1]), Math.max(b[2], c[2]),
                        Math.min(b[3], c[3]), Math.min(b[4], c[4]), Math.min(b[5], c[5])};
                }
            }
            box = b;
        }

        private record Event(double t, int child, boolean enter, Surf surf) {
        }

        boolean combined(boolean[] inside) {
            boolean any = false, all = true, others = false;
            for (int i = 0; i < inside.length; i++) {
                any |= inside[i];
                all &= inside[i];
                others |= i > 0 && inside[i];
            }
            return op == Csg.Operation.UNION ? any : op == Csg.Operation.INTERSECTION ? all : inside[0] && !others;
        }

        @Override
        List<Span> spans(Line l) {
            int n = children.size();
            List<Event> events = new ArrayList<>();
            for (int i = 0; i < n; i++) {
                Node c = children.get(i);
                if (c.box != null && !meets(c.box, l, Double.NEGATIVE_INFINITY, Double.POSITIVE_INFINITY)) {
                    continue;
                }
                boolean hole = op == Csg.Operation.DIFFERENCE && i > 0;
                for (Span s : c.spans(l)) {
                    Surf in = s.in, out = s.out;
                    if (hole) {
                        in = in == null ? null : in.flipped();
                        out = out == null ? null : out.flipped();
                    }
                    events.add(new Event(s.t0, i, true, in));
                    events.add(new Event(s.t1, i, false, out));
                }
            }
            // in order of t; at equal t, in the children's order (the sort is stable)
            events.sort((x, y) -> Double.compare(x.t, y.t));
            boolean[] inside = new boolean[n];
            boolean state = false;
            List<Span> out = new ArrayList<>();
            double start = 0;
            Surf startSurf = null;
            for (int a = 0; a < events.size();) {
                double t = events.get(a).t;
                Surf into = null, outOf = null;
                boolean intoSet = false, outSet = false;
                int b = a;
                for (; b < events.size() && events.get(b).t == t; b++) {
                    Event e = events.get(b);
                    inside[e.child] = e.enter;
                    boolean towardResult = op == Csg.Operation.DIFFERENCE && e.child > 0 ? !e.enter : e.enter;
                    if (towardResult && !intoSet) {
                        into = e.surf;
                        intoSet = true;
                    } else if (!towardResult && !outSet) {
                        outOf = e.surf;
                        outSet = true;
                    }
                }
                a = b;
                boolean now = combined(inside);
                if (now && !state) {
                    start = t;
                    startSurf = into;
                } else if (!now && state) {
                    out.add(new Span(start, startSurf, t, outOf));
                }
                state = now;
            }
            return out;
        }
    }

    /** A group of shapes (a definition placed by instances): the nearest of them. */
    private static final class GroupNode extends Node {
        final List<Node> children;

        GroupNode(List<Node> children) {
            this.children = children;
            double[] b = null;
            for (Node c : children) {
                if (c.box == null) {
                    b = null;
                    break;
                }
                b = b == null ? c.box.clone() : new double[] {Math.min(b[0], c.box[0]), Math.min(b[1], c.box[1]),
                    Math.min(b[2], c.box[2]), Math.max(b[3], c.box[3]), Math.max(b[4], c.box[4]), Math.max(b[5], c.box[5])};
            }
            box = b;
        }

        @Override
        Surf hit(Line l, double tMax) {
            Surf best = null;
            double limit = tMax;
            for (Node c : children) {
                if (c.box != null && !meets(c.box, l, 0, limit)) {
                    continue;
                }
                Surf s = c.hit(l, limit);
                if (s != null && s.t < limit) {
                    best = s;
                    limit = s.t;
                }
            }
            return best;
        }
    }

    private static Vec3 unit(Vec3 v) {
        return v.times(1 / v.length());
    }

    /** A box padded by 1e-9 of its magnitude. */
    private static double[] padded(double x0, double y0, double z0, double x1, double y1, double z1) {
        double mag = Math.max(1, Math.max(Math.max(Math.max(Math.abs(x0), Math.abs(y0)), Math.max(Math.abs(z0), Math.abs(x1))),
                Math.max(Math.abs(y1), Math.abs(z1))));
        double p = 1e-9 * mag;
        return new double[] {x0 - p, y0 - p, z0 - p, x1 + p, y1 + p, z1 + p};
    }

    /** Whether the line meets the box for some {@code t} in {@code [tMin, tMax]}. */
    private static boolean meets(double[] b, Line l, double tMin, double tMax) {
        double t0 = tMin, t1 = tMax;
        double[] os = {l.o.x(), l.o.y(), l.o.z()}, ds = {l.d.x(), l.d.y(), l.d.z()};
        for (int a = 0; a < 3; a++) {
            if (ds[a] == 0) {
                if (os[a] < b[a] || os[a] > b[3 + a]) {
                    return false;
                }
                continue;
            }
            double lo = (b[a] - os[a]) / ds[a], hi = (b[3 + a] - os[a]) / ds[a];
            if (lo > hi) {
                double t = lo;
                lo = hi;
                hi = t;
            }
            t0 = Math.max(t0, lo);
            t1 = Math.min(t1, hi);
            if (t0 > t1) {
                return false;
            }
        }
        return true;
    }

    // ----------------------------------------------------------------------------- the scene

    /** A top-level object: its shape and the material of each of its leaves. */
    private record Entry(Node node, WhittedMaterial[] materials) {
    }

    private final Scene scene;
    private final List<Entry> entries = new ArrayList<>();
    private final int depth;
    private long rays;

    /**
     * @throws IllegalArgumentException for a shape, material or light it does not know
     */
    public ReferenceTracer(Scene scene) {
        this.scene = scene;
        this.depth = scene.settings().depth();
        for (SceneObject object : scene.objects()) {
            int[] leaves = {0};
            Node node = build(object.shape(), leaves);
            if (leaves[0] != object.leafCount()) {
                throw new IllegalArgumentException("leaves of " + object.kind() + ": " + leaves[0] + " counted, "
                        + object.leafCount() + " in the scene");
            }
            WhittedMaterial[] m = new WhittedMaterial[leaves[0]];
            for (int i = 0; i < m.length; i++) {
                if (!(object.material(i) instanceof WhittedMaterial w)) {
                    throw new IllegalArgumentException("unknown material " + object.material(i));
                }
                m[i] = w;
            }
            entries.add(new Entry(node, m));
        }
        for (Light l : scene.lights()) {
            if (!(l instanceof DirectionalLight || l instanceof PointLight || l instanceof SpotLight
                    || l instanceof AreaLight)) {
                throw new IllegalArgumentException("unknown light " + l);
            }
        }
    }

    /** The node of a shape, its leaves numbered from {@code leaves[0]} on, depth first. */
    private static Node build(Shape s, int[] leaves) {
        if (s instanceof Sphere sp) {
            return new SphereNode(sp.center(), sp.radius(), leaves[0]++);
        } else if (s instanceof Plane pl) {
            return new PlaneNode(pl.point(), pl.normal(), leaves[0]++);
        } else if (s instanceof Triangle t) {
            return new TriangleNode(t.v0(), t.v1(), t.v2(), leaves[0]++);
        } else if (s instanceof TriangleMesh mesh) {
            return new MeshNode(mesh, leaves[0]++);
        } else if (s instanceof Box b) {
            return new BoxNode(b.min(), b.max(), leaves[0]++);
        } else if (s instanceof Cylinder c) {
            return new TubeNode(c.base(), c.radius(), c.cap(), c.radius(), c.isOpen(), leaves[0]++);
        } else if (s instanceof Cone c) {
            return new TubeNode(c.base(), c.baseRadius(), c.cap(), c.capRadius(), c.isOpen(), leaves[0]++);
        } else if (s instanceof Disc d) {
            return new DiscNode(d, leaves[0]++);
        } else if (s instanceof Torus t) {
            return new TorusNode(t.major(), t.minor(), leaves[0]++);
        } else if (s instanceof Transformed t) {
            return new TransformNode(build(t.shape(), leaves), t.transform());
        } else if (s instanceof Csg c) {
            List<Node> children = new ArrayList<>();
            for (Shape child : c.children()) {
                children.add(build(child, leaves));
            }
            return new CsgNode(c.operation(), children);
        } else if (s instanceof Bvh group) {
            List<Node> children = new ArrayList<>();
            for (Shape child : group.shapes()) {
                children.add(build(child, leaves));
            }
            return new GroupNode(children);
        }
        throw new IllegalArgumentException("the shape " + s.getClass().getSimpleName());
    }

    public long rays() {
        return rays;
    }

    /** The image at the scene's camera, {@code width x height}, one ray through each pixel's centre: linear RGB, row by row. */
    public double[] render(int width, int height) {
        Camera cam = scene.camera();
        Vec3 e = cam.position(), f = cam.lookAt().minus(e);
        double d = f.length();
        f = f.times(1 / d);
        Vec3 right = unit(f.cross(cam.up()));
        Vec3 up = unit(right.cross(f));
        double l = 2 * d * Math.tan(Math.toRadians(cam.fovDegrees()) / 2);
        double[] out = new double[3 * width * height];
        for (int j = 0; j < height; j++) {
            for (int i = 0; i < width; i++) {
                double x = -l / 2 + (i + 0.5) * l / width, y = (height / 2.0 - (j + 0.5)) * l / width;
                Vec3 through = cam.lookAt().plus(right.times(x)).plus(up.times(y));
                double[] c = color(e, unit(through.minus(e)), 0);
                System.arraycopy(c, 0, out, 3 * (j * width + i), 3);
            }
        }
        return out;
    }

    // ------------------------------------------------------------------------ intersection

    /** The nearest surface ahead, closer than {@code tMax}, and its material; null when none. */
    private record Found(Surf surf, WhittedMaterial material) {
    }

    private Found closest(Vec3 o, Vec3 d, double tMax) {
        Line l = new Line(o, d);
        Surf best = null;
        Entry which = null;
        double limit = tMax;
        for (Entry e : entries) {
            if (e.node.box != null && !meets(e.node.box, l, 0, limit)) {
                continue;
            }
            Surf s = e.node.hit(l, limit);
            if (s != null && s.t > 0 && s.t < limit) {
                best = s;
                which = e;
                limit = s.t;
            }
        }
        return best == null ? null : new Found(best, which.materials[best.leaf]);
    }

    /** A point 1e-9 of its magnitude off the surface, on the side {@code side} points to. */
    private static Vec3 off(Vec3 p, Vec3 side) {
        double m = Math.max(1, p.maxAbs());
        return p.plus(side.times(1e-9 * m));
    }

    // ------------------------------------------------------------------------------ shading

    /** The colour seen from {@code o} along the unit {@code d}, after {@code level} secondary rays. */
    private double[] color(Vec3 o, Vec3 d, int level) {
        rays++;
        Found hit = closest(o, d, Double.POSITIVE_INFINITY);
        Rgb bg = scene.background();
        if (hit == null) {
            return new double[] {bg.r(), bg.g(), bg.b()};
        }
        WhittedMaterial m = hit.material;
        Vec3 x = hit.surf.p, g = hit.surf.n;
        boolean entering = g.dot(d) <= 0;
        if (!entering) {
            g = g.negate();
        }
        Vec3 n = g;
        boolean smooth = hit.surf.shading != null;
        if (smooth) {
            Vec3 s = hit.surf.shading;
            n = s.dot(g) < 0 ? s.negate() : s;
        }
        double[] c = {m.color().r(), m.color().g(), m.color().b()};
        Rgb ia = scene.ambient();
        double[] out = {m.kd() * ia.r() * c[0], m.kd() * ia.g() * c[1], m.kd() * ia.b() * c[2]};
        if ((m.kd() > 0 || m.ks() > 0) && !m.color().isBlack()) {
            for (Light light : scene.lights()) {
                for (double[] ls : samples(light, x)) {
                    Vec3 l = new Vec3(ls[0], ls[1], ls[2]);
                    double nl = n.dot(l);
                    if (!(nl > 0) || smooth && !(g.dot(l) > 0)) {
                        continue;
                    }
                    double[] pass = transmission(off(x, g), l, ls[3]);
                    if (pass == null) {
                        continue;
                    }
                    Vec3 h = unit(l.minus(d));
                    double nh = n.dot(h);
                    double f = m.kd() * nl + (nh > 0 ? m.ks() * Math.pow(nh, m.n()) : 0);
                    for (int k = 0; k < 3; k++) {
                        out[k] += f * ls[4 + k] * pass[k] * c[k];
                    }
                }
            }
        }
        if (level >= depth || m.color().isBlack()) {
            return out;
        }
        double cosI = -n.dot(d);
        Vec3 about = n;
        if (smooth && !(cosI > 0)) {
            about = g;
            cosI = -g.dot(d);
        }
        double reflect = m.ks(), refract = 0, eta = 0, cosT = 0;
        if (m.kt() > 0) {
            eta = entering ? 1 / m.ior() : m.ior();
            double k = 1 - eta * eta * (1 - cosI * cosI);
            if (k < 0) {
                reflect = m.ks() + m.kt();
            } else {
                cosT = Math.sqrt(k);
                double fr = fresnel(m, cosI, cosT, eta);
                reflect = m.ks() + m.kt() * fr;
                refract = m.kt() * (1 - fr);
            }
        }
        if (reflect > 0) {
            Vec3 r = d.minus(n.times(2 * d.dot(n)));
            if (smooth && !(r.dot(g) > 0)) {
                r = d.minus(g.times(2 * d.dot(g)));
            }
            double[] rc = color(off(x, g), unit(r), level + 1);
            for (int k = 0; k < 3; k++) {
                out[k] += reflect * c[k] * rc[k];
            }
        }
        if (refract > 0) {
            Vec3 t = d.times(eta).plus(about.times(eta * cosI - cosT));
            if (smooth && !(t.dot(g) < 0)) {
                double cg = -g.dot(d), kg = 1 - eta * eta * (1 - cg * cg);
                t = d.times(eta).plus(g.times(eta * cg - Math.sqrt(Math.max(kg, 0))));
            }
            double[] tc = color(off(x, g.negate()), unit(t), level + 1);
            for (int k = 0; k < 3; k++) {
                out[k] += refract * c[k] * tc[k];
            }
        }
        return out;
    }

    private static double fresnel(WhittedMaterial m, double cosI, double cosT, double eta) {
        if (m.fresnel() == Fresnel.OFF) {
            return 0;
        }
        if (m.fresnel() == Fresnel.SCHLICK) {
            double r0 = Math.pow((m.ior() - 1) / (m.ior() + 1), 2);
            return r0 + (1 - r0) * Math.pow(1 - (eta > 1 ? cosT : cosI), 5);
        }
        double rs = (eta * cosI - cosT) / (eta * cosI + cosT), rp = (cosI - eta * cosT) / (cosI + eta * cosT);
        return (rs * rs + rp * rp) / 2;
    }

    /**
     * What a shadow ray from {@code o} toward {@code l}, up to {@code dist}, keeps of its light
     * per channel: the product of {@code kt C} of the surfaces it crosses; null when one is opaque.
     */
    private double[] transmission(Vec3 o, Vec3 l, double dist) {
        double[] pass = {1, 1, 1};
        double left = dist;
        while (true) {
            rays++;
            Found hit = closest(o, l, left);
            if (hit == null) {
                return pass;
            }
            WhittedMaterial m = hit.material;
            if (!(m.kt() > 0) || m.color().isBlack()) {
                return null;
            }
            pass[0] *= m.kt() * m.color().r();
            pass[1] *= m.kt() * m.color().g();
            pass[2] *= m.kt() * m.color().b();
            Vec3 side = hit.surf.n.dot(l) > 0 ? hit.surf.n : hit.surf.n.negate();
            o = off(hit.surf.p, side);
            left -= hit.surf.t;
        }
    }

    /** The samples of a light seen from {@code x}: {L (unit, toward it), distance, I arriving (rgb)} each. */
    private static List<double[]> samples(Light light, Vec3 x) {
        List<double[]> out = new ArrayList<>();
        if (light instanceof DirectionalLight dl) {
            Vec3 l = dl.direction();
            out.add(new double[] {l.x(), l.y(), l.z(), Double.POSITIVE_INFINITY, dl.intensity().r(),
                dl.intensity().g(), dl.intensity().b()});
        } else if (light instanceof PointLight pl) {
            point(out, pl.position(), x, pl.intensity(), pl.attenuation(), 1);
        } else if (light instanceof SpotLight sl) {
            Vec3 toward = x.minus(sl.position());
            double cos = toward.dot(sl.axis()) / toward.length();
            double cr = Math.cos(Math.toRadians(sl.radius())), cf = Math.cos(Math.toRadians(sl.falloff()));
            double factor;
            if (cos >= cr) {
                factor = 1;
            } else if (cos <= cf) {
                factor = 0;
            } else {
                double s = (cos - cf) / (cr - cf);
                factor = s * s * (3 - 2 * s);
            }
            if (factor > 0) {
                point(out, sl.position(), x, sl.intensity(), sl.attenuation(), factor);
            }
        } else if (light instanceof AreaLight al) {
            double share = 1.0 / (al.nu() * al.nv());
            for (int b = 0; b < al.nv(); b++) {
                for (int a = 0; a < al.nu(); a++) {
                    Vec3 at = al.position().plus(al.u().times((a + 0.5) / al.nu() - 0.5))
                            .plus(al.v().times((b + 0.5) / al.nv() - 0.5));
                    point(out, at, x, al.intensity(), al.attenuation(), share);
                }
            }
        }
        return out;
    }

    private static void point(List<double[]> out, Vec3 at, Vec3 x, Rgb i, Attenuation a, double factor) {
        Vec3 l = at.minus(x);
        double r = l.length();
        if (!(r > 0)) {
            return;
        }
        double k = factor / (a.constant() + a.linear() * r + a.quadratic() * r * r);
        out.add(new double[] {l.x() / r, l.y() / r, l.z() / r, r, i.r() * k, i.g() * k, i.b() * k});
    }
}
