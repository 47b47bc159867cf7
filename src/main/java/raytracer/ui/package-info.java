/**
 * The desktop window (Swing with FlatLaf, RSyntaxTextArea for the editor): the image rendered
 * progressively, the scene editor and its errors, the settings, the pixel inspector. The only
 * package that touches Swing. It depends on the scene language, the renderer, the image output
 * and the layers below them, and holds no part of the shading model: the inspector's terms come
 * from {@link raytracer.render.Tracer#explain}.
 */
package raytracer.ui;
