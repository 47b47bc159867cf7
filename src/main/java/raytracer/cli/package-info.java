/**
 * The command line (picocli): {@code render} turns a scene file into an image headless; with
 * no subcommand the program opens the window. The outermost layer with {@code raytracer.ui}.
 */
package raytracer.cli;
