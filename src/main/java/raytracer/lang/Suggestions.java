package raytracer.lang;

import java.util.Collection;
import java.util.Locale;

/** Spelling suggestions for misspelt words, and lists of words in messages. Stateless; thread-safe. */
final class Suggestions {

    /** The longest word for which a suggestion is looked for. */
    static final int MAX_LENGTH = 64;

    private Suggestions() {
    }

    /**
     * " (did you mean 'sphere'?)" when one of {@code known} is within a small edit distance of
     * {@code word}, otherwise "".
     */
    static String suggestion(String word, Collection<String> known) {
        String best = closest(word, known);
        return best == null ? "" : " (did you mean '" + best + "'?)";
    }

    /**
     * The word of {@code known} nearest to {@code word} (ignoring case) if it is within one edit
     * for words of up to five letters and two edits for longer ones, otherwise null.
     */
    static String closest(String word, Collection<String> known) {
        if (word.length() > MAX_LENGTH) {
            return null; // no one misspells a word this long; and the distance costs its length squared
        }
        String best = null;
        int bestDistance = Integer.MAX_VALUE;
        String w = word.toLowerCase(Locale.ROOT);
        int allowed = word.length() <= 5 ? 1 : 2;
        for (String k : known) {
            if (Math.abs(k.length() - w.length()) > allowed) {
                continue; // at least that many edits apart
            }
            int d = distance(w, k.toLowerCase(Locale.ROOT));
            if (d < bestDistance || (d == bestDistance && best != null && k.compareTo(best) < 0)) {
                best = k;
                bestDistance = d;
            }
        }
        return best != null && bestDistance <= allowed ? best : null;
    }

    /**
     * Edit distance counting an insertion, a deletion, a substitution or a swap of two adjacent
     * letters as one edit (the optimal string alignment distance): "ligth" is one edit from "light".
     */
    static int distance(String a, String b) {
        int[][] d = new int[a.length() + 1][b.length() + 1];
        for (int i = 0; i <= a.length(); i++) {
            d[i][0] = i;
        }
        for (int j = 0; j <= b.length(); j++) {
            d[0][j] = j;
        }
        for (int i = 1; i <= a.length(); i++) {
            for (int j = 1; j <= b.length(); j++) {
                int cost = a.charAt(i - 1) == b.charAt(j - 1) ? 0 : 1;
                d[i][j] = Math.min(d[i - 1][j - 1] + cost, Math.min(d[i - 1][j], d[i][j - 1]) + 1);
                if (i > 1 && j > 1 && a.charAt(i - 1) == b.charAt(j - 2) && a.charAt(i - 2) == b.charAt(j - 1)) {
                    d[i][j] = Math.min(d[i][j], d[i - 2][j - 2] + 1);
                }
            }
        }
        return d[a.length()][b.length()];
    }

    /** "a, b and c" (or "a, b or c"). */
    static String list(Collection<String> items, String conjunction) {
        StringBuilder sb = new StringBuilder();
        int i = 0;
        for (String item : items) {
            if (i > 0) {
                sb.append(i == items.size() - 1 ? " " + conjunction + " " : ", ");
            }
            sb.append(item);
            i++;
        }
        return sb.toString();
    }
}
