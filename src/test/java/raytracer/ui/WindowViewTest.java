package raytracer.ui;

import static org.assertj.core.api.Assertions.assertThat;

import java.awt.Point;
import java.awt.event.KeyEvent;
import org.assertj.swing.core.MouseButton;
import org.junit.jupiter.api.Test;

class WindowViewTest extends WindowTestSupport {

    @Test
    void wheelZoomsAboutThePointerDragPansAndFitAndActualSizeRestore() throws Exception {
        openAndRender(scene("head-on.scene", HEAD_ON));
        ImageView view = edt(frame::view);
        assertThat(edt(view::isFit)).isTrue();
        double fit = edt(view::scale);
        assertThat(edt(() -> frame.status().zoom.getText())).isEqualTo("Fit (" + Math.round(fit * 100) + " %)");

        // the wheel zooms in by 1.25 a notch, keeping the pixel under the pointer there
        Point p = pointOf(40, 10);
        robot.moveMouse(view, p);
        robot.rotateMouseWheel(-2); // where the pointer is (with a component, the robot first moves to its centre)
        await("the zoom", () -> !edt(view::isFit), RENDER_TIMEOUT);
        robot.waitForIdle();
        assertThat(edt(view::scale)).isCloseTo(fit * 1.25 * 1.25, org.assertj.core.data.Offset.offset(1e-9));
        assertThat(edt(() -> view.pixelAt(p.x, p.y))).isEqualTo(new Point(40, 10));

        // dragging moves the image with the pointer
        Point q = new Point(p.x + 60, p.y + 30);
        robot.pressMouse(view, p, MouseButton.LEFT_BUTTON);
        robot.moveMouse(view, new Point(p.x + 20, p.y + 10));
        robot.moveMouse(view, q);
        robot.releaseMouse(MouseButton.LEFT_BUTTON);
        robot.waitForIdle();
        assertThat(edt(() -> view.pixelAt(q.x, q.y))).isEqualTo(new Point(40, 10));
        assertThat(edt(() -> frame.inspector().shown())).as("a drag is not a click").isNull();

        shortcut(KeyEvent.VK_1);
        await("actual size", () -> edt(view::scale) == 1.0, RENDER_TIMEOUT);
        assertThat(edt(() -> frame.status().zoom.getText())).isEqualTo("100 %");
        shortcut(KeyEvent.VK_0);
        await("fit", () -> edt(view::isFit), RENDER_TIMEOUT);
        assertThat(edt(view::scale)).isEqualTo(fit);
    }
}
