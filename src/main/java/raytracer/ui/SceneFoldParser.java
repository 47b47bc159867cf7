package raytracer.ui;

import java.util.ArrayList;
import java.util.List;
import javax.swing.text.BadLocationException;
import javax.swing.text.Segment;
import org.fife.ui.rsyntaxtextarea.RSyntaxTextArea;
import org.fife.ui.rsyntaxtextarea.folding.Fold;
import org.fife.ui.rsyntaxtextarea.folding.FoldParser;
import org.fife.ui.rsyntaxtextarea.folding.FoldType;

/**
 * The folds of a scene: every block in braces that spans lines, found by one scan of the text
 * that skips comments and strings. RSyntaxTextArea asks for the folds again at each change of
 * the number of lines, on the event thread: the library's CurlyFoldParser tokenizes every line to
 * do so, which in a scene of 10,000 lines holds the typing of a line break for a third of a second;
 * this scan takes a few milliseconds. Stateless.
 */
final class SceneFoldParser implements FoldParser {

    @Override
    public List<Fold> getFolds(RSyntaxTextArea textArea) {
        List<Fold> folds = new ArrayList<>();
        Segment text = new Segment();
        try {
            textArea.getDocument().getText(0, textArea.getDocument().getLength(), text);
        } catch (BadLocationException e) {
            return folds;
        }
        Fold current = null;
        char[] a = text.array;
        int begin = text.offset, end = text.offset + text.count;
        try {
            for (int i = begin; i < end; i++) {
                char c = a[i];
                if (c == '/' && i + 1 < end && a[i + 1] == '/') {
                    while (i < end && a[i] != '\n') {
                        i++;
                    }
                } else if (c == '/' && i + 1 < end && a[i + 1] == '*') {
                    i += 2;
                    while (i + 1 < end && !(a[i] == '*' && a[i + 1] == '/')) {
                        i++;
                    }
                    i++;
                } else if (c == '"') {
                    i++;
                    while (i < end && a[i] != '"' && a[i] != '\n') {
                        i++;
                    }
                } else if (c == '{') {
                    int offset = i - begin;
                    current = current == null ? new Fold(FoldType.CODE, textArea, offset)
                            : current.createChild(FoldType.CODE, offset);
                    if (current.getParent() == null) {
                        folds.add(current);
                    }
                } else if (c == '}' && current != null) {
                    current.setEndOffset(i - begin);
                    Fold parent = current.getParent();
                    if (current.isOnSingleLine()) {
                        if (!current.removeFromParent()) {
                            folds.remove(folds.size() - 1);
                        }
                    }
                    current = parent;
                }
            }
        } catch (BadLocationException e) {
            // the document changed under the scan: the next change asks again
        }
        return folds;
    }
}
