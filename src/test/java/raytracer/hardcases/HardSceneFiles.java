package raytracer.hardcases;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import raytracer.geometry.Triangle;
import raytracer.math.Vec3;

/**
 * Writes the hard-case scene files that hold tessellated meshes ({@code closed-mesh.scene},
 * {@code grazing-mesh.scene}) from {@link Meshes}, with every coordinate written so that it
 * reads back as the same double. Run from the repository root:
 * {@code java -cp target/classes:target/test-classes raytracer.hardcases.HardSceneFiles}.
 */
final class HardSceneFiles {

    private HardSceneFiles() {
    }

    static String vector(Vec3 v) {
        return "<" + v.x() + ", " + v.y() + ", " + v.z() + ">";
    }

    static String triangles(List<Triangle> mesh, String material) {
        StringBuilder sb = new StringBuilder();
        for (Triangle t : mesh) {
            sb.append("triangle { vertices ").append(vector(t.v0())).append(' ').append(vector(t.v1())).append(' ')
                    .append(vector(t.v2())).append("  material ").append(material).append(" }\n");
        }
        return sb.toString();
    }

    public static void main(String[] args) throws IOException {
        Path dir = Path.of("scenes", "hard");
        Files.writeString(dir.resolve("closed-mesh.scene"), """
                // Hard case 4: a sphere of radius 1 tessellated in 12 bands and 24 segments (528
                // triangles; each pole is a fan of 24 triangles around one vertex), seen from an
                // oblique camera and with the pole facing the image's centre. No ray may pass
                // between two triangles, so no background pixel lies inside the silhouette.
                // Written by raytracer.hardcases.HardSceneFiles.
                image  { width 64  height 64 }
                camera { position <0.3, -0.7, 4.1>  look_at <0, 0, 0>  up <0.1, 1, 0.2>  fov 30 }
                ambient 0.3
                light directional { direction <1, 2, 3>  intensity 0.7 }
                material white { color 0.9 }
                """ + triangles(Meshes.uvSphere(Vec3.ZERO, 1, 12, 24), "white"));
        Files.writeString(dir.resolve("grazing-mesh.scene"), """
                // Hard case 7: a tessellated sphere (12 bands, 24 segments) alone, lit from the side
                // so that its terminator, where the light is 85 to 90 degrees from the normal, runs
                // down the middle of the picture. It is a mirror: its reflected rays must all see
                // the sky, and no facet may shadow itself. Written by raytracer.hardcases.HardSceneFiles.
                image  { width 64  height 64 }
                camera { position <0, 0.5, 4>  look_at <0, 0, 0>  up <0, 1, 0>  fov 36 }
                render { depth 5 }
                ambient 0.1
                background rgb(0.2, 0.4, 0.6)
                light directional { direction <1, 0.1, 0.05>  intensity 0.9 }
                material mirror { color rgb(0.9, 0.8, 0.7)  kd 0.7  ks 0.3  n 20 }
                """ + triangles(Meshes.uvSphere(Vec3.ZERO, 1, 12, 24), "mirror"));
    }
}
