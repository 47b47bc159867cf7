package raytracer.ui;

import java.awt.BorderLayout;
import java.awt.Color;
import java.awt.Font;
import java.io.IOException;
import java.io.InputStream;
import java.util.ArrayList;
import java.util.List;
import javax.swing.JPanel;
import javax.swing.event.DocumentEvent;
import javax.swing.event.DocumentListener;
import javax.swing.text.Element;
import org.fife.ui.rsyntaxtextarea.AbstractTokenMakerFactory;
import org.fife.ui.rsyntaxtextarea.ErrorStrip;
import org.fife.ui.rsyntaxtextarea.RSyntaxDocument;
import org.fife.ui.rsyntaxtextarea.RSyntaxTextArea;
import org.fife.ui.rsyntaxtextarea.SyntaxScheme;
import org.fife.ui.rsyntaxtextarea.Theme;
import org.fife.ui.rsyntaxtextarea.Token;
import org.fife.ui.rsyntaxtextarea.TokenMakerFactory;
import org.fife.ui.rsyntaxtextarea.folding.FoldParserManager;
import org.fife.ui.rsyntaxtextarea.parser.AbstractParser;
import org.fife.ui.rsyntaxtextarea.parser.DefaultParseResult;
import org.fife.ui.rsyntaxtextarea.parser.DefaultParserNotice;
import org.fife.ui.rsyntaxtextarea.parser.ParseResult;
import org.fife.ui.rsyntaxtextarea.parser.ParserNotice;
import org.fife.ui.rtextarea.RTextScrollPane;
import raytracer.lang.SceneError;

/**
 * The scene editor: RSyntaxTextArea with the scene language's highlighting, line numbers, code
 * folding on braces, undo, and the scene errors of the last render marked in place (underlined,
 * with the message as tooltip, and a mark on the strip beside the scroll bar). Tells whether its text differs from the
 * text last loaded or saved. Used on the event thread only.
 */
final class SceneEditor extends JPanel {

    private static final Color ERROR_COLOR = new Color(0xE0, 0x30, 0x30);

    static {
        AbstractTokenMakerFactory factory = (AbstractTokenMakerFactory) TokenMakerFactory.getDefaultInstance();
        factory.putMapping(SceneTokenMaker.SYNTAX_STYLE, SceneTokenMaker.class.getName());
        FoldParserManager.get().addFoldParserMapping(SceneTokenMaker.SYNTAX_STYLE, new SceneFoldParser());
    }

    /** Makes sure the scene language's highlighter is registered (this class's static part has run). */
    static void registerLanguage() {
    }

    private final RSyntaxTextArea area = new RSyntaxTextArea(30, 60);
    private final RTextScrollPane scroll;
    private final ErrorMarks marks = new ErrorMarks();
    private String savedText = "";
    private boolean dirty;
    private Runnable dirtyListener = () -> {
    };

    SceneEditor() {
        super(new BorderLayout());
        area.setName("editor");
        area.setSyntaxEditingStyle(SceneTokenMaker.SYNTAX_STYLE);
        applyTheme(area);
        area.setCodeFoldingEnabled(true);
        area.setAntiAliasingEnabled(true);
        area.setTabSize(4);
        area.setTabsEmulated(true);
        area.setMarkOccurrences(true);
        area.setHighlightCurrentLine(true);
        area.setAnimateBracketMatching(false);
        area.addParser(marks);
        scroll = new RTextScrollPane(area, true);
        scroll.setIconRowHeaderEnabled(true);
        scroll.setBorder(null);
        add(scroll, BorderLayout.CENTER);
        ErrorStrip strip = new ErrorStrip(area);
        strip.setName("errorStrip");
        add(strip, BorderLayout.LINE_END);
        area.getDocument().addDocumentListener(new DocumentListener() {
            @Override
            public void insertUpdate(DocumentEvent e) {
                changed();
            }

            @Override
            public void removeUpdate(DocumentEvent e) {
                changed();
            }

            @Override
            public void changedUpdate(DocumentEvent e) {
            }
        });
    }

    /** The editor's colours for the light or the dark theme. */
    void applyTheme(boolean dark) {
        applyTheme(area, dark);
    }

    private static void applyTheme(RSyntaxTextArea area) {
        applyTheme(area, javax.swing.UIManager.getLookAndFeel() instanceof com.formdev.flatlaf.FlatDarkLaf);
    }

    private static void applyTheme(RSyntaxTextArea area, boolean dark) {
        try (InputStream in = RSyntaxTextArea.class.getResourceAsStream(
                "/org/fife/ui/rsyntaxtextarea/themes/" + (dark ? "dark.xml" : "idea.xml"))) {
            if (in != null) {
                Theme.load(in).apply(area);
            }
        } catch (IOException e) {
            // keep the built-in colours
        }
        area.setFont(new Font(Font.MONOSPACED, Font.PLAIN, 13));
        // fields in a colour of their own, so that a statement's keyword stands out from its fields
        SyntaxScheme scheme = area.getSyntaxScheme();
        Font plain = area.getFont();
        scheme.getStyle(Token.DATA_TYPE).foreground = dark ? new Color(0xD0, 0x8C, 0xE0) : new Color(0x87, 0x10, 0x94);
        scheme.getStyle(Token.DATA_TYPE).font = plain;
        scheme.getStyle(Token.FUNCTION).foreground = dark ? new Color(0x5C, 0xC8, 0xE0) : new Color(0x00, 0x62, 0x7A);
        scheme.getStyle(Token.FUNCTION).font = plain;
        scheme.getStyle(Token.LITERAL_NUMBER_HEXADECIMAL).foreground =
                scheme.getStyle(Token.LITERAL_NUMBER_FLOAT).foreground;
        area.setSyntaxScheme(scheme);
    }

    RSyntaxTextArea textArea() {
        return area;
    }

    /** Called when the text becomes different from, or equal again to, the saved text. */
    void onDirtyChange(Runnable r) {
        this.dirtyListener = r;
    }

    /** Replaces the text, forgets the undo history and counts the text as saved. */
    void load(String text) {
        area.setText(text);
        area.discardAllEdits();
        area.setCaretPosition(0);
        savedText = area.getText();
        setDirty(false);
    }

    String text() {
        return area.getText();
    }

    /** The current text is now what is on disk. */
    void markSaved() {
        savedText = area.getText();
        setDirty(false);
    }

    boolean isDirty() {
        return dirty;
    }

    private void changed() {
        setDirty(!area.getText().equals(savedText));
    }

    private void setDirty(boolean d) {
        if (d != dirty) {
            dirty = d;
            dirtyListener.run();
        }
    }

    /** Marks {@code errors} in the text (an empty list clears the marks). */
    void showErrors(List<SceneError> errors) {
        marks.errors = List.copyOf(errors);
        area.forceReparsing(marks);
    }

    /** Offsets of the marked errors, as the editor shows them (for tests). */
    List<ParserNotice> errorNotices() {
        return area.getParserNotices();
    }

    /** Puts the caret on 1-based (line, column) and selects {@code length} characters (code points). */
    void goTo(int line, int column, int length) {
        int start = offsetOf(line, column);
        area.setCaretPosition(advance(area.getDocument(), start, lineEnd(line), Math.max(0, length)));
        area.moveCaretPosition(start);
        area.requestFocusInWindow();
    }

    /**
     * The document offset of 1-based (line, column), clamped into the document. Columns count code
     * points, as the scene language's errors do: an emoji is one column and two chars of the
     * document.
     */
    int offsetOf(int line, int column) {
        Element root = area.getDocument().getDefaultRootElement();
        int l = Math.max(0, Math.min(root.getElementCount() - 1, line - 1));
        Element e = root.getElement(l);
        int max = Math.max(e.getStartOffset(), e.getEndOffset() - 1);
        return advance(area.getDocument(), e.getStartOffset(), max, Math.max(0, column - 1));
    }

    /** The offset {@code codePoints} code points after {@code from} in {@code doc}, at most {@code limit}. */
    private static int advance(javax.swing.text.Document doc, int from, int limit, int codePoints) {
        if (codePoints == 0 || from >= limit) {
            return from;
        }
        javax.swing.text.Segment s = new javax.swing.text.Segment();
        try {
            doc.getText(from, (int) Math.min(limit - from, 2L * codePoints), s); // a code point is at most 2 chars
        } catch (javax.swing.text.BadLocationException e) {
            return Math.min(limit, from + codePoints);
        }
        int i = s.offset, end = s.offset + s.count, n = 0;
        while (i < end && n < codePoints) {
            i += Character.isHighSurrogate(s.array[i]) && i + 1 < end && Character.isLowSurrogate(s.array[i + 1]) ? 2 : 1;
            n++;
        }
        return from + (i - s.offset);
    }

    /** The number of code points from {@code from} to {@code to} in {@code doc}. */
    private static int codePoints(javax.swing.text.Document doc, int from, int to) {
        try {
            String t = doc.getText(from, Math.max(0, to - from));
            return t.codePointCount(0, t.length());
        } catch (javax.swing.text.BadLocationException e) {
            return Math.max(0, to - from);
        }
    }

    private int lineEnd(int line) {
        Element root = area.getDocument().getDefaultRootElement();
        Element e = root.getElement(Math.max(0, Math.min(root.getElementCount() - 1, line - 1)));
        return Math.max(e.getStartOffset(), e.getEndOffset() - 1);
    }

    /** 1-based line and column of the caret. */
    int[] caretLineColumn() {
        int dot = area.getCaretPosition();
        Element root = area.getDocument().getDefaultRootElement();
        int l = root.getElementIndex(dot);
        return new int[] {l + 1, codePoints(area.getDocument(), root.getElement(l).getStartOffset(), dot) + 1};
    }

    /**
     * Hands the errors of the last render to the editor's notice machinery; positions are turned
     * into offsets against the document as it is when the editor asks, so that a mark stays on
     * its line while lines above it are edited.
     */
    private final class ErrorMarks extends AbstractParser {
        List<SceneError> errors = List.of();

        @Override
        public ParseResult parse(RSyntaxDocument doc, String style) {
            DefaultParseResult result = new DefaultParseResult(this);
            Element root = doc.getDefaultRootElement();
            result.setParsedLines(0, root.getElementCount() - 1);
            List<ParserNotice> notices = new ArrayList<>();
            for (SceneError e : errors) {
                int line = Math.max(0, Math.min(root.getElementCount() - 1, e.line() - 1));
                Element el = root.getElement(line);
                int lineEnd = Math.max(el.getStartOffset(), el.getEndOffset() - 1);
                int start = advance(doc, el.getStartOffset(), lineEnd, Math.max(0, e.column() - 1));
                int len = Math.max(1, advance(doc, start, lineEnd, Math.max(1, e.length())) - start);
                DefaultParserNotice n = new DefaultParserNotice(this, e.message(), line, start, len);
                n.setLevel(ParserNotice.Level.ERROR);
                n.setColor(ERROR_COLOR);
                n.setToolTipText(e.line() + ":" + e.column() + ": " + e.message());
                notices.add(n);
            }
            notices.forEach(result::addNotice);
            return result;
        }
    }
}
