// A stand-in for the `vscode` module: just what extension/src/environment.ts reads, settable by the test.
const state = { settings: {}, folders: [], trusted: true, extensions: {} };
module.exports = {
  __state: state,
  workspace: {
    getConfiguration: (section) => ({ get: (key) => state.settings[`${section}.${key}`] }),
    get workspaceFolders() {
      return state.folders.map((p) => ({ uri: { fsPath: p } }));
    },
    get isTrusted() {
      return state.trusted;
    },
  },
  extensions: { getExtension: (id) => state.extensions[id] },
};
