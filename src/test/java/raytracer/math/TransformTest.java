package raytracer.math;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

class TransformTest {

    @Test
    void scaleThenRotateThenTranslate() {
        // (1, 0, 0) scaled by 2 -> (2, 0, 0); a quarter turn about z -> (0, 2, 0); moved by (1, 1, 1).
        Transform t = Transform.of(new Vec3(2, 2, 2), new Vec3(0, 0, 90), new Vec3(1, 1, 1));
        assertEquals(new Vec3(1, 3, 1), t.point(new Vec3(1, 0, 0)));
        // Directions ignore the translation.
        assertEquals(new Vec3(0, 2, 0), t.direction(new Vec3(1, 0, 0)));
    }

    @Test
    void rotationsApplyAboutXThenYThenZ() {
        // y about x by 90 -> z; z about y by 90 -> x; x about z by 90 -> y.
        Transform t = Transform.rotateDegrees(new Vec3(90, 90, 90));
        assertEquals(new Vec3(0, 1, 0), t.point(new Vec3(0, 1, 0)));
        // Order matters: about z first would give a different image of y.
        Transform zFirst = Transform.rotateDegrees(new Vec3(0, 0, 90)).then(Transform.rotateDegrees(new Vec3(0, 90, 0)))
                .then(Transform.rotateDegrees(new Vec3(90, 0, 0)));
        assertEquals(new Vec3(0, -1, 0), zFirst.point(new Vec3(0, 1, 0))); // y -> -x -> z -> -y
    }

    @Test
    void rightHandRuleAndExactQuarterTurns() {
        assertEquals(new Vec3(0, 0, 1), Transform.rotateDegrees(new Vec3(90, 0, 0)).point(new Vec3(0, 1, 0)));
        assertEquals(new Vec3(0, 0, -1), Transform.rotateDegrees(new Vec3(0, 90, 0)).point(new Vec3(1, 0, 0)));
        assertEquals(new Vec3(-1, 0, 0), Transform.rotateDegrees(new Vec3(0, 0, 180)).point(new Vec3(1, 0, 0)));
        assertEquals(new Vec3(0, -1, 0), Transform.rotateDegrees(new Vec3(0, 0, -90)).point(new Vec3(1, 0, 0)));
    }

    @Test
    void normalsUseTheInverseTranspose() {
        // Squash y by 1/2: the plane x + y = 0 becomes x + 2y = 0, whose normal is (1, 2, 0).
        Transform t = Transform.scale(1, 0.5, 1);
        assertEquals(new Vec3(1, 2, 0), t.normal(new Vec3(1, 1, 0)));
    }

    @Test
    void uniformScaleIsRecognisedThroughRotations() {
        assertEquals(3, Transform.of(new Vec3(3, 3, 3), new Vec3(10, 20, 30), new Vec3(5, 0, 0)).uniformScale(), 1e-12);
        assertTrue(Double.isNaN(Transform.scale(1, 2, 1).uniformScale()));
        assertEquals(2, Transform.scale(-2, -2, -2).uniformScale(), 0);
    }

    @Test
    void zeroScaleIsRefusedAndIdentityIsKnown() {
        assertThrows(IllegalArgumentException.class, () -> Transform.scale(1, 0, 1));
        assertTrue(Transform.of(new Vec3(1, 1, 1), Vec3.ZERO, Vec3.ZERO).isIdentity());
    }
}
