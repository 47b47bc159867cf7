package raytracer.render;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicReference;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import raytracer.scene.Scene;

class RenderJobTest {

    private static double[] linear(Framebuffer fb) {
        double[] v = new double[fb.width() * fb.height() * 3];
        for (int y = 0; y < fb.height(); y++) {
            for (int x = 0; x < fb.width(); x++) {
                for (int c = 0; c < 3; c++) {
                    v[3 * (y * fb.width() + x) + c] = fb.get(x, y, c);
                }
            }
        }
        return v;
    }

    @ParameterizedTest
    @ValueSource(ints = {1, 2})
    void imageIsBitIdenticalWith1And2And7Threads(int samples) {
        // 97 x 61: tiles of every shape, including partial ones at the right and bottom edges.
        Scene scene = TestScenes.mirrors(97, 61, 5, samples);
        double[] one = linear(Renderer.render(scene, 1).framebuffer());
        double[] two = linear(Renderer.render(scene, 2).framebuffer());
        double[] seven = linear(Renderer.render(scene, 7).framebuffer());
        assertArrayEquals(one, two);
        assertArrayEquals(one, seven);
        assertEquals(0, Renderer.render(scene, 3).framebuffer().nonFiniteCount());
    }

    @Test
    void everyTileIsReportedOnceAndTheTilesCoverTheImageExactly() {
        Scene scene = TestScenes.mirrors(100, 70, 2, 1);
        List<Tile> finished = new CopyOnWriteArrayList<>();
        List<Tile> started = new CopyOnWriteArrayList<>();
        AtomicReference<RenderStats> end = new AtomicReference<>();
        RenderJob.Result result = Renderer.start(scene, 3, new TileListener() {
            @Override
            public void tileStarted(Tile tile) {
                started.add(tile);
            }

            @Override
            public void tileFinished(Tile tile, Framebuffer framebuffer) {
                finished.add(tile);
            }

            @Override
            public void renderFinished(RenderStats stats) {
                end.set(stats);
            }
        }).await();
        int[] cover = new int[100 * 70];
        for (Tile t : finished) {
            for (int y = t.y(); y < t.y() + t.height(); y++) {
                for (int x = t.x(); x < t.x() + t.width(); x++) {
                    cover[y * 100 + x]++;
                }
            }
        }
        for (int c : cover) {
            assertEquals(1, c);
        }
        assertEquals(started.size(), finished.size());
        assertEquals(4 * 3, finished.size()); // ceil(100/32) x ceil(70/32)
        assertEquals(RenderStats.Outcome.COMPLETED, end.get().outcome());
        assertEquals(result.stats(), end.get());
        assertTrue(result.stats().rays() >= 100 * 70, "at least one primary ray per pixel");
    }

    @Test
    void tilesStartFromTheCentre() {
        List<Tile> tiles = TileOrder.centreOut(320, 320, 32);
        Tile first = tiles.get(0);
        // The four tiles around the centre (128..192) come first.
        assertTrue(first.x() == 128 || first.x() == 160);
        assertTrue(first.y() == 128 || first.y() == 160);
        assertEquals(100, tiles.size());
        assertEquals(tiles, TileOrder.centreOut(320, 320, 32), "deterministic");
    }

    @Test
    void cancelStopsPromptlyAndKeepsFinishedTiles() throws InterruptedException {
        Scene scene = TestScenes.mirrors(1600, 1200, 5, 3);
        CountDownLatch firstTile = new CountDownLatch(1);
        ConcurrentHashMap<Integer, Boolean> done = new ConcurrentHashMap<>();
        RenderJob job = Renderer.start(scene, 2, new TileListener() {
            @Override
            public void tileFinished(Tile tile, Framebuffer framebuffer) {
                done.put(tile.index(), true);
                firstTile.countDown();
            }
        });
        assertTrue(firstTile.await(30, TimeUnit.SECONDS));
        long t0 = System.nanoTime();
        job.cancel();
        RenderJob.Result r = job.await();
        long waited = System.nanoTime() - t0;
        assertEquals(RenderStats.Outcome.CANCELLED, r.stats().outcome());
        assertTrue(r.stats().tilesDone() < r.stats().tilesTotal());
        assertEquals(done.size(), r.stats().tilesDone());
        // Workers stop before their next row: far less than the whole render would take.
        assertTrue(waited < TimeUnit.SECONDS.toNanos(5), "cancel took " + waited / 1e6 + " ms");
    }

    @Test
    void aFailingListenerFailsTheRenderWithoutHangingIt() {
        Scene scene = TestScenes.mirrors(64, 64, 1, 1);
        RenderJob job = Renderer.start(scene, 2, new TileListener() {
            @Override
            public void tileFinished(Tile tile, Framebuffer framebuffer) {
                throw new IllegalStateException("listener broke");
            }
        });
        RenderException e = assertThrows(RenderException.class, job::await);
        assertTrue(e.getMessage().contains("listener broke"));
    }
}
