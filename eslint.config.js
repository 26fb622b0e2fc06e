// ESLint for every TypeScript part (web, server, tests); `npm run lint` runs it
// with Prettier's check and clang-format's, and `npm test` runs `npm run lint`.
import js from "@eslint/js";
import tseslint from "typescript-eslint";
import globals from "globals";

export default tseslint.config(
  { ignores: ["**/dist/**", "**/build/**", "**/node_modules/**", "tests/.out/**", "**/*.generated.ts"] },
  js.configs.recommended,
  ...tseslint.configs.recommended,
  {
    languageOptions: { globals: { ...globals.browser, ...globals.node } },
    rules: {
      "@typescript-eslint/no-unused-vars": ["error", { argsIgnorePattern: "^_", varsIgnorePattern: "^_", caughtErrors: "none" }],
      "no-constant-condition": ["error", { checkLoops: false }],
      // A closure may read a variable that is assigned once, after it is made (an import object calling back into the instance).
      "prefer-const": ["error", { ignoreReadBeforeAssign: true }],
    },
  },
);
